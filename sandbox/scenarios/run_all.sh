#!/usr/bin/env bash
# Runs every KUKA scenario (K1, K1g, K3, K3-lemniscate, K4) under the solvers
# it is compared with, into OUT/<scenario>-<solver>/ (log.csv, events.csv,
# metrics.json, PNG plots), then prints one line per run. docs/results.md
# reports these runs.
#   sandbox/scenarios/run_all.sh [OUT] [HIERARCH]
# OUT defaults to sandbox-out/all, HIERARCH to build/bin/hierarch.
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
out="${1:-$root/sandbox-out/all}"
bin="${2:-$root/build/bin/hierarch}"
[[ -x "$bin" ]] || { echo "run_all.sh: no hierarch binary at $bin (build first)" >&2; exit 2; }
mkdir -p "$out"
status=0
run() {  # scenario solver
  local dir="$out/$1-$2"
  if "$bin" sandbox run "$here/$1.yaml" --solver "$2" --out "$dir" > "$dir.txt" 2>&1; then
    echo "ok      $1 ($2): $dir"
  else
    echo "FAILED  $1 ($2): $dir (see $dir.txt)"; status=1
  fi
}
mkdir -p "$out"
run k1_priority_switching ghc
run k1_priority_switching hqp
run k1g_priority_switching_gravity ghc
[[ -f "$here/k2_contact_force.yaml" ]] && run k2_contact_force ghc
for s in ghc hqp; do run k3_ghc_vs_hqp "$s"; run k3_lemniscate "$s"; done
run k4_ghc_vs_weighted ghc
run k4_weighted_ratio_1e-1 weighted
run k4_weighted_ratio_1e-3 weighted
exit $status
