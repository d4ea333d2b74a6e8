#!/usr/bin/env python3
"""The K2 rows of docs/results.md that metrics.json has no key for, from a run's events.csv and
log.csv: the time of the first contact (events.csv "state 'contact'"), the steady contact force and
the horizontal error in contact (log.csv `contact_force`, `err_ee_xy`, means over the last second
of the run) and the largest |tau| of any joint from the contact on (`tau_*`).

  sandbox/sweeps/k2_contact_rows.py RUN_DIR [RUN_DIR ...]

RUN_DIR: a `hierarch sandbox run --out` directory of k2_contact_force.yaml, e.g. a case of
sandbox/sweeps/k2_solvers.yaml. Prints one markdown row per run.
"""
import csv
import os
import re
import sys


def row(run):
    with open(os.path.join(run, "events.csv"), newline="") as f:
        contact = next((float(r["time"]) for r in csv.DictReader(f) if r["event"] == "state 'contact'"), None)
    with open(os.path.join(run, "log.csv"), newline="") as f:
        log = list(csv.DictReader(f))
    end = float(log[-1]["time"])
    last = [r for r in log if float(r["time"]) >= end - 1.0]
    force = sum(float(r["contact_force"]) for r in last) / len(last)
    xy = sum(float(r["err_ee_xy"]) for r in last) / len(last)
    taus = [k for k in log[0] if re.fullmatch(r"tau_.+", k)]
    tau = max((abs(float(r[k])) for r in log if contact is not None and float(r["time"]) >= contact for k in taus),
              default=float("nan"))
    at = f"{contact:.2f} s" if contact is not None else "no contact"
    return f"| {os.path.basename(os.path.normpath(run))} | {at} | {force:.4f} | {xy:.2e} | {tau:.2f} |"


def main():
    if len(sys.argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    print("| run | contact at | steady contact force (N) | horizontal error in contact (m) | max \\|τ\\| in contact (N·m) |")
    print("|---|---|---:|---:|---:|")
    status = 0
    for run in sys.argv[1:]:
        try:
            print(row(run))
        except (OSError, KeyError, ValueError, IndexError, ZeroDivisionError) as e:
            print(f"k2_contact_rows.py: {run}: {e}", file=sys.stderr)
            status = 2
    return status


if __name__ == "__main__":
    sys.exit(main())
