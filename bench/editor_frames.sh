#!/usr/bin/env bash
# Editor frame times at 1280x720 under Xvfb (Mesa llvmpipe), each case with --frame-stats:
#   idle-empty       an empty document
#   idle-humanoid    the 15-DOF humanoid sample
#   debug-humanoid   the humanoid in structure debug (F5 ragdoll, motor jog)
#   evolve-humanoid  the humanoid while its evolution keeps every core busy (workers are nicer)
#   evolve-1dof      the 1-DOF hopper evolving: generations end every second or so, new bests switch in
# Usage: bench/editor_frames.sh [BUILD_DIR] [OUT_DIR]; prints one line per case and writes
# OUT_DIR/editor_frames.json. Targets (issue 6): median <= 16.7 ms idle, <= 33 ms during
# evolution, no frame above 100 ms. Skipped without gac-editor or xvfb-run.
set -euo pipefail
BUILD="${1:-build}"
OUT="${2:-$BUILD/bench-editor}"
EDITOR="$BUILD/bin/gac-editor"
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
run evolve-1dof 'click Evolution\nclick Start evolution\nframes 900\n' "$(sample 1dof)"

field() { sed -n "s/.*\"$2\": *\([0-9.e+-]*\).*/\1/p" "$1" | head -1; }
cases="idle-empty idle-humanoid debug-humanoid evolve-humanoid evolve-1dof"
{
  echo "{"
  separator=""
  for case in $cases; do
    printf '%s  "%s": {"median_ms": %s, "p95_ms": %s, "max_ms": %s, "frames": %s, "generation_reached": %s}' \
      "$separator" "$case" "$(field "$OUT/$case.json" median_ms)" "$(field "$OUT/$case.json" p95_ms)" \
      "$(field "$OUT/$case.json" max_ms)" "$(field "$OUT/$case.json" frames)" \
      "$(field "$OUT/$case-state.json" generation)"
    separator=$',\n'
  done
  printf '\n}\n'
} >"$OUT/editor_frames.json"
for case in $cases; do
  printf '%-16s median %6s ms  p95 %6s ms  max %7s ms  (%s frames, %s cores, generation %s)\n' "$case" \
    "$(field "$OUT/$case.json" median_ms)" "$(field "$OUT/$case.json" p95_ms)" "$(field "$OUT/$case.json" max_ms)" \
    "$(field "$OUT/$case.json" frames)" "$(nproc)" "$(field "$OUT/$case-state.json" generation)"
done
