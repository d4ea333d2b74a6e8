#!/usr/bin/env bash
# The main job. Installs what is missing, builds, verifies the rigid-body
# dynamics of the shipped robot models against Bullet and finite differences,
# then runs scenario K1 (GHC priority switching on the KUKA LWR4, the GHC
# paper's experiment A) in closed loop against Bullet and prints where its
# log, metrics and plots are.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
"$root/.ci/install-dependencies.sh"
"$root/.ci/build.sh" > "$root/build.log" 2>&1 || { tail -50 "$root/build.log"; exit 1; }

status=0
for model in "$root"/sandbox/models/*.urdf; do
  echo
  "$root/build/bin/hierarch" model info "$model" | head -6
  "$root/build/bin/hierarch" model check "$model" --samples 100 || status=1
done
echo
if [[ $status -eq 0 ]]; then
  echo "summary: every shipped model agrees with Bullet (1e-8) and finite differences (1e-6)"
else
  echo "summary: some model check FAILED (see above)"
fi

echo
echo "scenario K1 (GHC): sandbox/scenarios/k1_priority_switching.yaml"
out="$root/sandbox-out/k1_priority_switching"
"$root/build/bin/hierarch" sandbox run "$root/sandbox/scenarios/k1_priority_switching.yaml" --solver ghc --out "$out" \
  || status=1
echo "K1 outputs: $out (metrics.json, log.csv, events.csv)"
shopt -s nullglob
plots=("$out"/*.png)
if [[ ${#plots[@]} -gt 0 ]]; then
  echo "K1 plots:"
  for p in "${plots[@]}"; do echo "  $p"; done
else
  echo "K1 plots: none (gnuplot missing?)"
fi
echo "all KUKA scenarios: sandbox/scenarios/run_all.sh (docs/results.md)"
exit $status
