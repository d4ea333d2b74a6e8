#!/usr/bin/env bash
# Regenerates the tables of docs/results.md that come from sweeps: runs each
# sweep of sandbox/sweeps/ (or the ones named) with `hierarch sandbox sweep`
# into OUT/<sweep>/ (a directory per case with its command.txt, metrics.json,
# log.csv; sweep.csv, sweep.md), then writes OUT/tables.md, every sweep's
# table under its name. Each number of those tables is a metric of a case's
# metrics.json (the case's command.txt reruns it alone), but for the H1 rows of
# h1_contact_windows.py and the K2 rows of k2_contact_rows.py, computed from
# the runs' log.csv and events.csv, and the H3 rows of h3_extreme_rows.py.
#   sandbox/sweeps/regenerate.sh [OUT] [HIERARCH] [SWEEP.yaml ...]
# OUT defaults to sandbox-out/sweeps, HIERARCH to build/bin/hierarch; JOBS=N
# (environment) runs N cases at once (default: each sweep's `jobs:`, 2).
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
out="${1:-$root/sandbox-out/sweeps}"
bin="${2:-$root/build/bin/hierarch}"
shift $(( $# < 2 ? $# : 2 ))
[[ -x "$bin" ]] || { echo "regenerate.sh: no hierarch binary at $bin (build first)" >&2; exit 2; }
sweeps=("$@")
[[ ${#sweeps[@]} -gt 0 ]] || sweeps=("$here"/*.yaml)
mkdir -p "$out"
tables="$out/tables.md"
echo "# Sweep tables ($(date -u +%Y-%m-%dT%H:%MZ), $(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo 'no git'))" > "$tables"
status=0
for sweep in "${sweeps[@]}"; do
  name="$(basename "$sweep" .yaml)"
  jobs=()
  [[ -n "${JOBS:-}" ]] && jobs=(--jobs "$JOBS")
  "$bin" sandbox sweep "$sweep" --out "$out/$name" "${jobs[@]}" > "$out/$name.txt" 2>&1
  case $? in
    0) echo "ok      $name: $out/$name/sweep.md" ;;
    1) echo "ok      $name: $out/$name/sweep.md (some cases not ok: see their status; some sweeps expect it)" ;;
    *) echo "FAILED  $name (bad input or no table; see $out/$name.txt)"; status=1 ;;
  esac
  { echo; echo "## $name"; echo; [[ -f "$out/$name/sweep.md" ]] && cat "$out/$name/sweep.md" || echo "(no table: see $name.txt)"; } >> "$tables"
  # K2: the rows metrics.json has no key for, from the runs' events.csv and log.csv.
  if [[ "$name" == k2_solvers ]] && compgen -G "$out/$name/0*/log.csv" > /dev/null; then
    { echo; echo "\`sandbox/sweeps/k2_contact_rows.py $out/$name/0*\`:"; echo;
      python3 "$here/k2_contact_rows.py" "$out/$name"/0*/; } >> "$tables" || status=1
  fi
  # H1: the rows metrics.json has no key for, from the runs' log.csv and events.csv.
  if [[ "$name" == h1_quasistatic || "$name" == h1_icub_quasistatic ]] && compgen -G "$out/$name/0*/log.csv" > /dev/null; then
    { echo; echo "\`sandbox/sweeps/h1_contact_windows.py $out/$name/0*\`:"; echo;
      python3 "$here/h1_contact_windows.py" "$out/$name"/0*/; } >> "$tables" || status=1
  fi
  # H3: the rows at the CoM's extreme and the step times, from the lean-stance runs' log.csv.
  if [[ "$name" == h3_stances ]] && compgen -G "$out/$name/00[013]*/log.csv" > /dev/null; then
    { echo; echo "\`sandbox/sweeps/h3_extreme_rows.py $out/$name/00[013]*\`:"; echo;
      python3 "$here/h3_extreme_rows.py" "$out/$name"/00[013]*/; } >> "$tables" || status=1
  fi
done
echo "tables: $tables"
exit $status
