#!/usr/bin/env bash
# A walker on a fixed evaluation budget (deterministic, not timed): seeds 1, 2 and 3, fixed
# in advance, each evolved for EVALUATIONS evaluations with `gac study`; at least two of the
# three must end below MAX_ERROR % final error while walking upright (no ground contact but
# the feet, torso within 30 degrees, joint limits within 2 degrees, no blow-up).
# The stated errors are regression guards measured on main, not the < 1 % goal: see
# docs/results.md for where the walkers stand. With HOLDS ("holds"), a seed counts only if its
# best also ends below MAX_ERROR % re-simulated at the reference physics (`gac bench-sim
# --fidelity --best`: 1/960 s, 50 iterations), so a gait that works at the sample's step alone
# does not pass.
# Usage: walker_check.sh GAC SAMPLE_DIR EVALUATIONS MAX_ERROR [holds]
set -euo pipefail
gac="$(realpath "$1")"
sample="$2"
evaluations="$3"
max_error="$4"
holds="${5:-}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

"$gac" study "$sample" --seeds 3 --first-seed 1 --max-evaluations "$evaluations" --budget-seconds 0 \
  --threads 2 --out "$work/study" --quiet
jq -r '.projects[0].runs[] | "seed \(.seed): \(.final_error_percent) %, upright \(.walks_upright), tilt \(.worst_tilt_deg), limits \(.max_joint_limit_violation_deg)"' \
  "$work/study/results.json"
passed=0
while read -r seed directory; do
  if [ "$holds" = holds ]; then
    best="$directory/best.genome.json"
    # "... final error X % here, Y % at the reference ..." (exit 1 when Y > 2X: not asked here)
    line=$("$gac" bench-sim "$sample" --fidelity --genomes 0 --best "$best" --threads 2 </dev/null | grep "best.genome.json" || true)
    echo "$line"
    at_reference=$(sed -n 's/.*, \([0-9.e+-]*\) % at the reference.*/\1/p' <<<"$line")
    [ -n "$at_reference" ] || { echo "FAIL: no error at the reference for seed $seed" >&2; exit 1; }
    awk -v e="$at_reference" -v max="$max_error" 'BEGIN { exit !(e < max) }' || continue
  fi
  passed=$((passed + 1))
done < <(jq -r --argjson max "$max_error" \
  '.projects[0].runs[] | select(.walks_upright and .final_error_percent < $max) | "\(.seed) \(.directory)"' \
  "$work/study/results.json")
what="upright below $max_error %${holds:+ (and below it at the reference)}"
if [ "$passed" -lt 2 ]; then
  echo "FAIL: $passed of 3 seeds ended $what after $evaluations evaluations" >&2
  exit 1
fi
echo "ok: $passed of 3 seeds $what"
