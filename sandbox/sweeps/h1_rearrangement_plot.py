#!/usr/bin/env python3
"""docs/results/h1_rearrangement_speed.png: the right hand's force (log.csv `force_rh_force`, the
low-passed Bullet force fed to the force task) over the first contact of the H1 quasi-static runs of
sandbox/sweeps/h1_quasistatic.yaml, T = 0.08 s against T = 0.03 s, with the integral held during
the rearrangement (the default) and kept integrating (the former behaviour). Needs gnuplot.

  sandbox/sweeps/h1_rearrangement_plot.py SWEEP_DIR OUT.png [--from 1.3] [--to 2.0]

SWEEP_DIR: the sweep's output (sandbox-out/sweeps/h1_quasistatic), whose cases 000, 001, 003, 004
are t008 hold, t008 keep, t003 hold, t003 keep.
"""
import argparse
import csv
import os
import subprocess
import sys
import tempfile

CASES = [("000", "T = 0.08 s, integral held"), ("003", "T = 0.03 s, integral held"),
         ("001", "T = 0.08 s, integral kept (former)"), ("004", "T = 0.03 s, integral kept (former)")]


def series(run, t0, t1):
    with open(os.path.join(run, "log.csv"), newline="") as f:
        return [(float(r["time"]), float(r["force_rh_force"])) for r in csv.DictReader(f)
                if t0 <= float(r["time"]) <= t1]


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("sweep")
    p.add_argument("png")
    p.add_argument("--from", dest="t0", type=float, default=1.3)
    p.add_argument("--to", dest="t1", type=float, default=2.0)
    a = p.parse_args()
    runs = {d[:3]: os.path.join(a.sweep, d) for d in os.listdir(a.sweep) if d[:3].isdigit()}
    with tempfile.TemporaryDirectory() as tmp:
        plots = []
        for i, (case, title) in enumerate(CASES):
            if case not in runs:
                print(f"h1_rearrangement_plot.py: no case {case} in {a.sweep}", file=sys.stderr)
                return 2
            data = os.path.join(tmp, f"{case}.dat")
            with open(data, "w") as f:
                f.writelines(f"{t} {x}\n" for t, x in series(runs[case], a.t0, a.t1))
            style = "lw 2" if i < 2 else "lw 1 dt 2"
            plots.append(f"'{data}' using 1:2 with lines {style} title '{title}'")
        script = (f"set terminal pngcairo size 900,450\nset output '{a.png}'\n"
                  "set xlabel 'time (s)'\nset ylabel 'right hand force (N)'\nset grid\n"
                  "set title 'H1 quasi-static GHC, first contact (entry 1.34 s): rearrangement period T'\n"
                  "set key bottom right\nset arrow from graph 0, first 30 to graph 1, first 30 nohead dt 3\n"
                  "plot " + ", ".join(plots) + "\n")
        subprocess.run(["gnuplot"], input=script, text=True, check=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
