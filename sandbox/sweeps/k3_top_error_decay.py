#!/usr/bin/python3
"""docs/results.md, K3: the top task's error after a switch decays at the PD's
slower pole (kp 30, kd 20: 10 - sqrt(70) = 1.63 /s). Prints a task's logged
error at given times and the rate of an exponential fitted over a window.

  build/bin/hierarch sandbox run sandbox/scenarios/k3_ghc_vs_hqp.yaml --out /tmp/k3 --no-plots --no-replay
  sandbox/sweeps/k3_top_error_decay.py /tmp/k3/log.csv --task end_effector --fit 15,21 --at 20,23.9
"""
import argparse
import csv
import math


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("log", help="a run's log.csv")
    parser.add_argument("--task", default="end_effector")
    parser.add_argument("--fit", default="15,21", help="window t0,t1 (s) of the fit of log(error)")
    parser.add_argument("--at", default="20,23.9", help="times (s) to print the error at")
    args = parser.parse_args()
    t0, t1 = (float(v) for v in args.fit.split(","))
    times = [float(v) for v in args.at.split(",")]
    column = "err_" + args.task
    xs, ys, printed = [], [], set()
    with open(args.log, newline="") as f:
        for row in csv.DictReader(f):
            t, e = float(row["time"]), float(row[column])
            if t0 <= t <= t1 and e > 0.0:
                xs.append(t)
                ys.append(math.log(e))
            for at in times:
                if at not in printed and t >= at - 1e-9:
                    printed.add(at)
                    print(f"{args.task} error at t = {t:.3f} s: {e:.3e}")
    n = len(xs)
    if n < 2:
        raise SystemExit("k3_top_error_decay.py: fewer than two samples in the fit window")
    mx, my = sum(xs) / n, sum(ys) / n
    slope = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)
    print(f"fitted decay rate over [{t0:g}, {t1:g}] s: {-slope:.3f} /s (slower PD pole, kp 30 kd 20: {10 - math.sqrt(70):.3f} /s)")


if __name__ == "__main__":
    main()
