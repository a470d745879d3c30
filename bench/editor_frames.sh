#!/usr/bin/env bash
# Editor frame times at 1280x720 under Xvfb (Mesa llvmpipe): idle, and while an evolution
# of the humanoid sample keeps every core busy (its workers run at a lower priority).
# Usage: bench/editor_frames.sh [BUILD_DIR] [OUT_DIR]; prints one line per case and writes
# OUT_DIR/editor_frames.json. Targets (issue 6): median <= 16.7 ms idle, <= 33 ms during
# evolution, no frame above 100 ms.
set -euo pipefail
BUILD="${1:-build}"
OUT="${2:-$BUILD/bench-editor}"
EDITOR="$BUILD/bin/gac-editor"
SOURCE="$(cd "$(dirname "$0")/.." && pwd)"
SAMPLE="$SOURCE/samples/15dof-humanoid/15dof-humanoid.gac.json"
FRAMES=600
mkdir -p "$OUT"

run() {  # run NAME SCRIPT
  xvfb-run -a -s "-screen 0 1280x720x24" "$EDITOR" "$SAMPLE" --size 1280x720 --script "$2" \
    --frame-stats "$OUT/$1.json" --dump-state "$OUT/$1-state.json" 2>"$OUT/$1.log"
}

printf 'frames %d\n' "$FRAMES" >"$OUT/idle.txt"
# The panel stays open on the Run tab: its plots and the playing animation are drawn every frame.
printf 'click Evolution\nclick Start evolution\nframes %d\n' "$FRAMES" >"$OUT/evolution.txt"
run idle "$OUT/idle.txt"
run evolution "$OUT/evolution.txt"

field() { sed -n "s/.*\"$2\": *\([0-9.e+-]*\).*/\1/p" "$1" | head -1; }
{
  echo "{"
  for case in idle evolution; do
    printf '  "%s": {"median_ms": %s, "p95_ms": %s, "max_ms": %s, "frames": %s, "generation_reached": %s}' \
      "$case" "$(field "$OUT/$case.json" median_ms)" "$(field "$OUT/$case.json" p95_ms)" \
      "$(field "$OUT/$case.json" max_ms)" "$(field "$OUT/$case.json" frames)" \
      "$(field "$OUT/$case-state.json" generation)"
    [ "$case" = idle ] && echo "," || echo
  done
  echo "}"
} >"$OUT/editor_frames.json"
for case in idle evolution; do
  printf '%-10s median %6s ms  p95 %6s ms  max %7s ms  (%s frames, %s cores, generation %s)\n' "$case" \
    "$(field "$OUT/$case.json" median_ms)" "$(field "$OUT/$case.json" p95_ms)" "$(field "$OUT/$case.json" max_ms)" \
    "$(field "$OUT/$case.json" frames)" "$(nproc)" "$(field "$OUT/$case-state.json" generation)"
done
