#!/usr/bin/env python3
"""The two H1 rows of docs/results.md that metrics.json has no key for, from a run's log.csv and
events.csv: for each entry into a contact state `<hand>_contact` (rh, lh; events.csv "state
'rh_contact'"), over the force the force task is fed (log.csv `force_<hand>_force`: Bullet's
hand-table normal force, low-passed), its maximum over the whole contact state (until the next
state), its mean |F - TARGET| over the first 0.5 s from the entry into the state, and its mean
|F - TARGET| over the 0.5 s from the end of the rearrangement (the end of the force task's
priority transition scheduled in the state: events.csv "transition alpha(<hand>_force,<hand>_pos)
-> 0 over T s" at t, ending at t + T), which leaves out the time the force spends below its
reference while the task is inserted and raised.

  sandbox/sweeps/h1_contact_windows.py RUN_DIR [RUN_DIR ...] [--target 30] [--window 0.5]

RUN_DIR: a `hierarch sandbox run --out` directory, e.g. a case of h1_quasistatic.yaml
(sandbox-out/sweeps/h1_quasistatic/000_h1_table_push_t008). Prints one markdown row per run.
"""
import argparse
import csv
import math
import os
import re
import sys


def contact_states(events_csv):
    """[(hand, t_enter, t_leave, t_rearranged)] in time order; t_leave: the next state's entry or
    the end; t_rearranged: the end of the force task's transition above the position task."""
    entries, raises = [], []
    end = math.inf
    with open(events_csv, newline="") as f:
        for row in csv.DictReader(f):
            t = float(row["time"])
            m = re.fullmatch(r"state '(\w+)'", row["event"])
            r = re.match(r"transition alpha\((rh|lh)_force,\1_pos\) -> 0 over ([0-9.eE+-]+) s", row["event"])
            if m:
                entries.append((m.group(1), t))
            elif r:
                raises.append((r.group(1), t + float(r.group(2))))
            elif row["event"] == "end":
                end = t
    out = []
    for i, (state, t) in enumerate(entries):
        m = re.fullmatch(r"(rh|lh)_contact", state)
        if m:
            leave = entries[i + 1][1] if i + 1 < len(entries) else end
            done = [e for h, e in raises if h == m.group(1) and t <= e <= leave]
            out.append((m.group(1), t, leave, done[0] if done else math.nan))
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("runs", nargs="+")
    parser.add_argument("--target", type=float, default=30.0, help="the force set value (N), default 30")
    parser.add_argument("--window", type=float, default=0.5, help="the window from each contact state's entry (s)")
    args = parser.parse_args()
    print(f"| run | contacts (hand @ entry s) | max force over each contact state (N) | mean \\|F − {args.target:g}\\| over the first {args.window:g} s (N) | mean \\|F − {args.target:g}\\| over {args.window:g} s from the end of the rearrangement (N) |")
    print("|---|---|---|---|---|")
    status = 0
    for run in args.runs:
        try:
            contacts = contact_states(os.path.join(run, "events.csv"))
            columns = {f"force_{h}_force" for h, _, _, _ in contacts}
            series = {c: [] for c in columns}
            with open(os.path.join(run, "log.csv"), newline="") as f:
                for row in csv.DictReader(f):
                    t = float(row["time"])
                    for c in columns:
                        series[c].append((t, float(row[c])))
        except (OSError, KeyError, ValueError) as e:
            print(f"h1_contact_windows.py: {run}: {e}", file=sys.stderr)
            status = 2
            continue
        maxima, means, after, names = [], [], [], []
        for hand, t0, t1, t2 in contacts:
            s = series[f"force_{hand}_force"]
            inside = [x for t, x in s if t0 <= t < t1 and math.isfinite(x)]
            window = [abs(x - args.target) for t, x in s if t0 <= t < t0 + args.window and math.isfinite(x)]
            later = [abs(x - args.target) for t, x in s if t2 <= t < t2 + args.window and math.isfinite(x)]
            names.append(f"{hand} @ {t0:g}")
            maxima.append(f"{max(inside):.1f}" if inside else "—")
            means.append(f"{sum(window) / len(window):.1f}" if window else "—")
            after.append(f"{sum(later) / len(later):.2f}" if later else "—")
        print(f"| {os.path.basename(os.path.normpath(run))} | {', '.join(names)} | {', '.join(maxima)} | {', '.join(means)} | {', '.join(after)} |")
    return status


if __name__ == "__main__":
    sys.exit(main())
