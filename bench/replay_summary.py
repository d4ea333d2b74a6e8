#!/usr/bin/env python3
"""Markdown table of hierarch-replay-bench runs (Google Benchmark JSON, --benchmark_out).

    python3 bench/replay_summary.py before=before.json after=after.json

One row per replay and per labelled file: the CPU time of one Controller::update
(p50, p99, max, in µs) and the QP iterations of one update (max and mean), and,
with two files, the ratio of their p50 and p99 (second / first).
"""
import json
import sys


def load(path):
    rows = {}
    for b in json.load(open(path))["benchmarks"]:
        name = b["run_name"].replace("Replay/", "").split("/iterations")[0]
        rows[name] = b
    return rows


def main(argv):
    runs = []
    for arg in argv:
        label, _, path = arg.partition("=")
        runs.append((label, load(path)))
    if not runs:
        print(__doc__)
        return 2
    print("| replay | run | p50 µs | p99 µs | max µs | QP iterations max / mean |"
          + (" p50, p99 ratio |" if len(runs) == 2 else ""))
    print("|---|---|---:|---:|---:|---:|" + ("---:|" if len(runs) == 2 else ""))
    for name in runs[0][1]:
        for k, (label, rows) in enumerate(runs):
            b = rows.get(name)
            if b is None:
                continue
            if "error_message" in b:
                print(f"| {name} | {label} | error: {b['error_message']} | | | |")
                continue
            line = (f"| {name} | {label} | {b['p50_us']:.1f} | {b['p99_us']:.1f} | {b['max_us']:.0f} | "
                    f"{b['max_iterations']:.0f} / {b['mean_iterations']:.2f} |")
            if len(runs) == 2:
                first = runs[0][1].get(name)
                line += (f" {b['p50_us'] / first['p50_us']:.2f}, {b['p99_us'] / first['p99_us']:.2f} |"
                         if k == 1 and first and "p50_us" in first else " |")
            print(line)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
