#!/bin/bash
# Before/after of the rigid-body benchmarks (bench/model_benchmarks.cpp) in one
# run: two hierarch-bench binaries, e.g. one built at a base commit and one of
# this tree, run alternately ROUNDS times, pinned to one core, 7 repetitions
# each. For each row it prints the CPU-time median of each binary (the median
# over the rounds of each round's 7-repetition median) and after/before, as a
# Markdown table; rows the before binary lacks show only "after".
#
#   bench/compare_rigid_body.sh BEFORE_BIN AFTER_BIN [ROUNDS=3] [CPU=1] [MIN_TIME=0.2]
set -euo pipefail
before=$1
after=$2
rounds=${3:-3}
cpu=${4:-1}
min_time=${5:-0.2}
filter='^(CRBA|CRBAUpperTriangle|RNEA|FK\+6Jacobians|CentroidalMap|ForwardDynamics|ABA|MassMatrixLTL|MassMatrixDenseLLT|CRBA\+RNEA\+6Jacobians)/'
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "uptime before: $(uptime)" >&2
for r in $(seq "$rounds"); do
  for side in before after; do
    bin=$before
    [ "$side" = after ] && bin=$after
    taskset -c "$cpu" "$bin" --benchmark_filter="$filter" --benchmark_repetitions=7 \
      --benchmark_report_aggregates_only=true --benchmark_min_time="$min_time" \
      --benchmark_format=json > "$out/$side.$r.json"
  done
done
echo "uptime after: $(uptime)" >&2
python3 - "$out" "$rounds" <<'PY'
import json, statistics, sys
out, rounds = sys.argv[1], int(sys.argv[2])
def medians(side):
    per_row = {}
    for r in range(1, rounds + 1):
        for b in json.load(open(f"{out}/{side}.{r}.json"))["benchmarks"]:
            if b.get("aggregate_name") == "median":
                ns = b["cpu_time"] * {"ns": 1, "us": 1e3, "ms": 1e6}[b["time_unit"]]
                per_row.setdefault(b["run_name"], []).append(ns)
    return {k: statistics.median(v) for k, v in per_row.items()}
before, after = medians("before"), medians("after")
print("| benchmark | before (ns) | after (ns) | after/before |")
print("|---|---:|---:|---:|")
for name, a in after.items():
    b = before.get(name)
    print(f"| {name} | {b:.0f} | {a:.0f} | {a / b:.2f} |" if b else f"| {name} | — | {a:.0f} | — |")
PY
