#!/usr/bin/python3
"""docs/results.md, K3, "Why HQP chattered": a per-phase summary of an HQP
level trace (`solver.hqp.trace: FILE`, solvers/hqp/level_trace.hpp) and, with
--log, the integrated jerk of the run's log.csv split into the first second of
each phase and the rest.

  build/bin/hierarch sandbox run sandbox/scenarios/k3_ghc_vs_hqp.yaml --solver hqp \\
      --set 'controller.solver.hqp={trace: /tmp/k3_trace.csv}' --out /tmp/k3_hqp
  sandbox/sweeps/hqp_trace_summary.py /tmp/k3_trace.csv --phases 0,12,24,36,48,60 --log /tmp/k3_hqp/log.csv

Per phase and level: the rank kept, the smallest seen singular value relative
to the level's largest (min / 10th percentile / median), the steps where it is
below 1e-4, the steps with singularity-robust damping, the steps where the set
of active inequality rows changed, and the opposite-bound flips (a row active
at its upper bound at one step and at its lower bound at the next). With
--active, also the number of active inequality rows after the level (min /
median / max over the phase's steps; docs/performance.md, HqpWarm's trace:

  HIERARCH_HQP_TRACE=/tmp/warm.csv build/bin/hierarch-bench --benchmark_filter=HqpWarm/humanoid32/free/
  sandbox/sweeps/hqp_trace_summary.py /tmp/warm.csv --phases 0,1e9 --active).
"""
import argparse
import collections
import csv


def flips(rows):
    changes = opposite = 0
    previous = None
    for r in rows:
        active = set(r["active"].split())
        if previous is not None:
            changes += active != previous
            opposite += sum(1 for a in active if a[:-1] + ("-" if a[-1] == "+" else "+") in previous)
        previous = active
    return changes, opposite


def summarise_trace(path, bounds, dt, active=False):
    rows = list(csv.DictReader(open(path)))
    extra = " active rows: min / median / max |" if active else ""
    print("| phase [s] | level | rank (steps) | sigma_min/sigma_max: min / p10 / median | steps < 1e-4 | damped steps | active-set changes | opposite-bound flips |" + extra)
    print("|---|---:|---|---|---:|---:|---:|---:|" + ("---|" if active else ""))
    for lo, hi in zip(bounds[:-1], bounds[1:]):
        by_level = collections.defaultdict(list)
        for r in rows:
            if lo <= (int(r["step"]) - 1) * dt < hi:
                by_level[int(r["level"])].append(r)
        for level in sorted(by_level):
            rs = by_level[level]
            rel = sorted(float(r["sigma_min_seen"]) / float(r["sigma_max"]) if float(r["sigma_max"]) > 0 else 0.0 for r in rs)
            n = len(rel)
            ranks = collections.Counter(r["rank"] for r in rs)
            damped = sum(1 for r in rs if float(r["sr_damping"]) > 0)
            changes, opposite = flips(rs)
            counts = sorted(len(r["active"].split()) for r in rs)
            cell = f" {counts[0]} / {counts[n // 2]} / {counts[-1]} |" if active else ""
            print(f"| {lo:g}-{hi:g} | {level} | {', '.join(f'{k} ({v})' for k, v in sorted(ranks.items()))} | "
                  f"{rel[0]:.2e} / {rel[n // 10]:.2e} / {rel[n // 2]:.2e} | {sum(1 for v in rel if v < 1e-4)} | {damped} | {changes} | {opposite} |" + cell)


def summarise_jerk(path, bounds):
    rows = list(csv.DictReader(open(path)))
    t = [float(r["time"]) for r in rows]
    dt = t[1] - t[0]
    print("\n| phase [s] | jerk, first second | jerk, rest |")
    print("|---|---:|---:|")
    total = 0.0
    for lo, hi in zip(bounds[:-1], bounds[1:]):
        first = sum(float(r["jerk_abs"]) * dt for ti, r in zip(t, rows) if lo <= ti < min(lo + 1.0, hi))
        rest = sum(float(r["jerk_abs"]) * dt for ti, r in zip(t, rows) if lo + 1.0 <= ti < hi)
        total += first + rest
        print(f"| {lo:g}-{hi:g} | {first:.4g} | {rest:.4g} |")
    print(f"\ntotal {total:.4g}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("trace")
    parser.add_argument("--phases", default="0,12,24,36,48,60", help="phase boundaries in s")
    parser.add_argument("--dt", type=float, default=0.001, help="control period (s): trace step -> time")
    parser.add_argument("--log", help="the run's log.csv: integrated jerk per phase")
    parser.add_argument("--active", action="store_true", help="also the number of active inequality rows per level")
    args = parser.parse_args()
    bounds = [float(b) for b in args.phases.split(",")]
    summarise_trace(args.trace, bounds, args.dt, args.active)
    if args.log:
        summarise_jerk(args.log, bounds)


if __name__ == "__main__":
    main()
