#!/usr/bin/python3
"""docs/results.md, H3: the rows that metrics.json has no key for, from the
runs' log.csv: at the first lateral extreme of the CoM after t = 5 s (CoM y at
its largest) the controller's vertical foot forces and the torque norm, the
torque norm when the CoM next crosses the middle (y = 0), and the controller's
mean and largest step time.

  build/bin/hierarch sandbox sweep sandbox/sweeps/h3_stances.yaml --out /tmp/h3
  sandbox/sweeps/h3_extreme_rows.py /tmp/h3/000*/ /tmp/h3/001*/ /tmp/h3/003*/
"""
import csv
import math
import os
import sys


def rows(run_dir):
    with open(os.path.join(run_dir, "log.csv"), newline="") as f:
        for row in csv.DictReader(f):
            yield {k: float(v) for k, v in row.items() if v not in ("", None)}


def summarise(run_dir):
    data = list(rows(run_dir))
    taus = [k for k in data[0] if k.startswith("tau_") and k != "tau_norm"]
    norm = lambda r: math.sqrt(sum(r[k] ** 2 for k in taus))
    late = [r for r in data if r["time"] > 5.0]
    peak = max(late, key=lambda r: r["com_y"])
    after = [r for r in late if r["time"] > peak["time"]]
    middle = next((r for r, s in zip(after, after[1:]) if r["com_y"] > 0.0 >= s["com_y"]), after[-1])
    steps = [r["step_time_us"] for r in data]
    return (f"| {os.path.basename(os.path.normpath(run_dir))} | {peak['time']:.2f} s, y = {peak['com_y']:.4f} m | "
            f"{peak['fz_l_sole']:.0f} / {peak['fz_r_sole']:.0f} N | {norm(peak):.2f} N·m | "
            f"{middle['time']:.2f} s: {norm(middle):.2f} N·m | {sum(steps) / len(steps):.0f} / {max(steps):.0f} µs |")


def main(argv):
    if not argv:
        raise SystemExit(__doc__)
    print("| run | CoM extreme | `f_z` left / right | `‖τ‖` there | `‖τ‖` at the middle crossing | step time mean / max |")
    print("|---|---|---:|---:|---|---:|")
    for run_dir in argv:
        print(summarise(run_dir))


if __name__ == "__main__":
    main(sys.argv[1:])
