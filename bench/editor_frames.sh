#!/usr/bin/env bash
# Editor frame times at 1280x720 under Xvfb (Mesa llvmpipe), each case with --frame-stats:
#   idle-empty       an empty document
#   idle-humanoid    the 15-DOF humanoid sample
#   debug-humanoid   the humanoid in structure debug (F5 ragdoll, motor jog)
#   evolve-humanoid  the humanoid while its evolution keeps every core busy (workers are nicer)
#   evolve-1dof      the 1-DOF hopper evolving until its run ends (its 40 generations or a good
#                    solution): generations end every second or so, new bests switch in
#   workbench-humanoid  as a person watches a run (script `real_time`: the wall clock and the
#                    frame pacing of a person's session): the viewport plays the best, the
#                    camera is orbited by 30 drags, then it plays on until generation 3
# and the evaluations/s ratio: the humanoid's evolution in workbench-humanoid against headless
# `gac evolve` of the same document, both from their log.csv (generations 1 to 3), run in
# pairs (headless, editor) ROUNDS times (default 2) so that the others' load hits both alike.
# Both evolve the same genomes: headless runs the document's own number of generations (the
# dynamic mutation probability depends on it; `--generations 3` would evolve other, cheaper
# individuals) and is ended once generation 3 is logged; the bench checks both logs' bests agree.
# Headless runs 10 nicer, as the editor's workers do (EvolutionWorkspace::kWorkerNiceIncrement):
# on a shared machine the others' load would otherwise starve only the editor's workers.
# Usage: bench/editor_frames.sh [BUILD_DIR] [OUT_DIR]; prints one line per case and writes
# OUT_DIR/editor_frames.json. Targets (issues 6 and 13): median <= 16.7 ms idle and while
# watching a run, no frame above 100 ms, the editor's run at least 0.8x headless evaluations/s.
# Skipped without gac-editor or xvfb-run.
set -euo pipefail
BUILD="${1:-build}"
OUT="${2:-$BUILD/bench-editor}"
EDITOR="$BUILD/bin/gac-editor"
GAC="$BUILD/bin/gac"
ROUNDS="${ROUNDS:-2}"
SOURCE="$(cd "$(dirname "$0")/.." && pwd)"
if [ ! -x "$EDITOR" ] || ! command -v xvfb-run >/dev/null; then
  echo "editor_frames: needs $EDITOR and xvfb-run; skipped"
  exit 0
fi
mkdir -p "$OUT"
# A copy in OUT: an evolution writes its run directory next to the document (NAME.runs/).
sample() {
  cp "$SOURCE/samples/$1/$1.gac.json" "$OUT/$1.gac.json"
  echo "$OUT/$1.gac.json"
}
rm -rf "$OUT"/*.runs

run() {  # run CASE SCRIPT_TEXT [DOCUMENT]
  printf '%b' "$2" >"$OUT/$1.txt"
  xvfb-run -a -s "-screen 0 1280x720x24" "$EDITOR" ${3:+"$3"} --size 1280x720 --script "$OUT/$1.txt" \
    --frame-stats "$OUT/$1.json" --dump-state "$OUT/$1-state.json" 2>"$OUT/$1.log"
}

# The Evolution panel stays on its Run tab: plots and the playing animation are drawn every frame.
run idle-empty 'frames 300\n'
run idle-humanoid 'frames 600\n' "$(sample 15dof-humanoid)"
run debug-humanoid 'key f5\nkey 3\nframes 600\n' "$(sample 15dof-humanoid)"
run evolve-humanoid 'click Evolution\nclick Start evolution\nframes 600\n' "$(sample 15dof-humanoid)"
run evolve-1dof 'click Evolution\nclick Start evolution\nwait_until stopped timeout 600\n' "$(sample 1dof)"

# Evaluations per second from a run's log.csv between generation 1 and the last one logged
# (the first generation, twice as large and with the set-up, is the start line).
log_rate() {
  awk -F, 'NR > 1 && $1 <= 3 { if (!first) { e0 = $7; s0 = $8; first = 1 } e = $7; s = $8 }
           END { if (s > s0) printf "%.2f", (e - e0) / (s - s0); else print "null" }' "$1"
}
# The humanoid's evolution as a person watches it, paired with headless gac evolve.
workbench='real_time\nclick Evolution\nclick Start evolution\nwait_until generation 1 timeout 900\n'
for i in $(seq 30); do workbench+='drag 560 200 640 230\n'; done
workbench+='wait_until generation 3 timeout 900\n'
ratios=""
for round in $(seq "$ROUNDS"); do
  rm -rf "$OUT/headless-$round" "$OUT"/15dof-humanoid.runs
  nice -n 10 "$GAC" evolve "$SOURCE/samples/15dof-humanoid/15dof-humanoid.gac.json" --out "$OUT/headless-$round" \
    --seed 1 --quiet &
  headless=$!
  until awk -F, '$1 == 3 { found = 1 } END { exit !found }' "$OUT/headless-$round/log.csv" 2>/dev/null; do
    kill -0 "$headless" 2>/dev/null || { echo "editor_frames: headless gac evolve ended early" >&2; exit 1; }
    sleep 0.2
  done
  kill "$headless"
  wait "$headless" 2>/dev/null || true
  headless_rate="$(log_rate "$OUT/headless-$round/log.csv")"
  run workbench-humanoid "$workbench" "$(sample 15dof-humanoid)"
  editor_log="$(jq -r .run_directory "$OUT/workbench-humanoid-state.json")/log.csv"
  editor_rate="$(log_rate "$editor_log")"
  bests() { awk -F, 'NR > 1 && $1 <= 3 { print $2 }' "$1"; }
  [ "$(bests "$OUT/headless-$round/log.csv")" = "$(bests "$editor_log")" ] ||
    echo "editor_frames: round $round: the editor and headless evolved different bests (not the same evolution)" >&2
  ratio="$(awk -v a="$editor_rate" -v b="$headless_rate" 'BEGIN { printf "%.2f", a / b }')"
  printf 'round %s: headless %s evaluations/s, editor %s evaluations/s, ratio %s (load %s)\n' "$round" \
    "$headless_rate" "$editor_rate" "$ratio" "$(cut -d' ' -f1-3 /proc/loadavg)"
  ratios+="${ratios:+, }$ratio"
done

field() { sed -n "s/.*\"$2\": *\([0-9.e+-]*\).*/\1/p" "$1" | head -1; }
cases="idle-empty idle-humanoid debug-humanoid evolve-humanoid evolve-1dof workbench-humanoid"
{
  echo "{"
  separator=""
  for case in $cases; do
    printf '%s  "%s": {"median_ms": %s, "p95_ms": %s, "max_ms": %s, "frames": %s, "repainted_share": %s, "generation_reached": %s}' \
      "$separator" "$case" "$(field "$OUT/$case.json" median_ms)" "$(field "$OUT/$case.json" p95_ms)" \
      "$(field "$OUT/$case.json" max_ms)" "$(field "$OUT/$case.json" frames)" "$(field "$OUT/$case.json" repainted_share)" \
      "$(field "$OUT/$case-state.json" generation)"
    separator=$',\n'
  done
  printf ',\n  "evaluations_per_second_ratio": [%s]\n}\n' "$ratios"
} >"$OUT/editor_frames.json"
for case in $cases; do
  printf '%-16s median %6s ms  p95 %6s ms  max %7s ms  (%s frames, %s repainted, %s cores, generation %s)\n' "$case" \
    "$(field "$OUT/$case.json" median_ms)" "$(field "$OUT/$case.json" p95_ms)" "$(field "$OUT/$case.json" max_ms)" \
    "$(field "$OUT/$case.json" frames)" "$(field "$OUT/$case.json" repainted_share)" "$(nproc)" \
    "$(field "$OUT/$case-state.json" generation)"
done
echo "evaluations/s ratio, editor watching against headless gac evolve (one per round): $ratios"
