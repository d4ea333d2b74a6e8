#!/usr/bin/env python3
"""Task errors around the pushes of a run: how far the stance is from its
target when each push comes, and how fast it comes back (docs/results.md, H5).

Reads a run's events.csv (its `push N: ...` lines: the push times) and log.csv,
and for each push and each delay d (s) takes the row of log.csv at the push
time + d (the last row at or before it; a negative d is before the push).
Prints the mean over the first --pushes pushes for every column and delay, and
the values at every --every-th push, as Markdown tables.

  build/bin/hierarch sandbox run sandbox/scenarios/h5_pushes.yaml --solver weighted --duration 200 --out /tmp/w
  sandbox/sweeps/push_stance_errors.py /tmp/w --delays 0,0.3,1.99 --pushes 30
  sandbox/sweeps/push_stance_errors.py /tmp/w --delays=-0.002 --every 10 --columns err_posture,err_com
"""
import argparse
import bisect
import csv
import math
import os
import re
import sys

PUSH = re.compile(r"push (\d+):")


def push_times(run):
    times = []
    with open(os.path.join(run, "events.csv")) as f:
        for row in csv.DictReader(f):
            m = PUSH.match(row["event"])
            if m:
                times.append((int(m.group(1)), float(row["time"])))
    return times


def load_log(run, columns):
    with open(os.path.join(run, "log.csv")) as f:
        reader = csv.reader(f)
        header = next(reader)
        missing = [c for c in columns if c not in header]
        if missing:
            raise SystemExit("push_stance_errors.py: %s/log.csv has no column %s (its err_* columns: %s)" %
                             (run, ", ".join(missing), ", ".join(h for h in header if h.startswith("err_"))))
        it = header.index("time")
        index = [header.index(c) for c in columns]
        times, values = [], []
        for row in reader:
            times.append(float(row[it]))
            values.append([float(row[i]) for i in index])
    return times, values


def at(times, values, t):
    k = bisect.bisect_right(times, t + 1e-9) - 1
    return values[k] if k >= 0 else None


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("run", help="a run's output directory (events.csv and log.csv)")
    p.add_argument("--columns", default="err_posture,err_com")
    p.add_argument("--delays", default="-0.002,0.3,1.99", help="seconds after each push (negative: before; write --delays=-0.002,... for a negative first one)")
    p.add_argument("--pushes", type=int, default=30, help="the mean is over the first N pushes")
    p.add_argument("--every", type=int, default=0, help="also list every N-th push (0: no list)")
    args = p.parse_args(argv)
    for name in ("events.csv", "log.csv"):
        if not os.path.exists(os.path.join(args.run, name)):
            p.error("%s has no %s (a run's output directory: `hierarch sandbox run ... --out DIR`)" % (args.run, name))
    columns = [c for c in args.columns.split(",") if c]
    delays = [float(d) for d in args.delays.split(",") if d]
    pushes = push_times(args.run)
    if not pushes:
        raise SystemExit("push_stance_errors.py: %s/events.csv has no push" % args.run)
    times, values = load_log(args.run, columns)
    cells = {}
    for number, t in pushes:
        for d in delays:
            v = at(times, values, t + d)
            if v is not None:
                cells[(number, d)] = v
    first = [n for n, _ in pushes[:args.pushes]]
    print("Mean over pushes %d-%d (%s):\n" % (first[0], first[-1], args.run))
    print("| column | " + " | ".join("push %+g s" % d for d in delays) + " |")
    print("|---|" + "---:|" * len(delays))
    for c, name in enumerate(columns):
        row = []
        for d in delays:
            xs = [cells[(n, d)][c] for n in first if (n, d) in cells]
            row.append("%.4g" % (sum(xs) / len(xs)) if xs and all(math.isfinite(x) for x in xs) else "—")
        print("| %s | %s |" % (name, " | ".join(row)))
    if args.every > 0:
        print("\n| push | time (s) | " + " | ".join("%s at %+g s" % (name, d) for name in columns for d in delays) + " |")
        print("|---:|---:|" + "---:|" * (len(columns) * len(delays)))
        for number, t in pushes:
            if (number - 1) % args.every:
                continue
            row = ["%.4g" % cells[(number, d)][c] if (number, d) in cells else "—"
                   for c in range(len(columns)) for d in delays]
            print("| %d | %g | %s |" % (number, t, " | ".join(row)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
