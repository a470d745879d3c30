# What the X screen shows is what the editor drew (editor/app/window_platform.cpp): with software
# GL a frame copies into the window's buffer, and shows, only the pixels that changed (never
# swapping buffers), so a missed region would stay stale on the screen while the editor's own
# screenshots (read from that buffer) look right. A session that lets the ragdoll of structure
# debug fall (the 3-D view alone changes every frame), opens and closes the Evolution panel,
# orbits and zooms, then stays still: the screen captured from the
# X server must equal the editor's screenshot of that still frame, pixel for pixel.
source "$(dirname "$0")/lib.sh"
PNG_DIFF="$5"
cd "$WORK"
cp "$REPO/samples/15dof-humanoid/15dof-humanoid.gac.json" humanoid.gac.json
cat >session.txt <<SCRIPT
key f5
frames 30
click Stop debug
frames 3
click Evolution
frames 5
click Evolution
frames 5
click Evolution
frames 5
drag 560 200 700 260
wheel 2
frames 600
screenshot $WORK/drawn.png
frames 100000
SCRIPT
EXIT_CODE=0
xvfb-run -a -n $((100 + RANDOM % 800)) -s "-screen 0 1280x720x24" bash -c '
  editor="$1" work="$2"
  timeout 120 "$editor" "$work/humanoid.gac.json" --size 1280x720 --script "$work/session.txt" &
  pid=$!
  for i in $(seq 600); do [ -s "$work/drawn.png" ] && break; sleep 0.1; done
  [ -s "$work/drawn.png" ] || { kill $pid; echo "no screenshot" >&2; exit 1; }
  sleep 1  # still frames meanwhile: nothing changes, nothing more is shown
  import -window root "$work/screen.png"
  kill $pid' _ "$EDITOR" "$WORK" 2>"$WORK/stderr.txt" || EXIT_CODE=$?
cat "$WORK/stderr.txt" >&2
[ "$EXIT_CODE" -eq 0 ] || fail "the session under Xvfb failed ($EXIT_CODE)"
differing="$("$PNG_DIFF" drawn.png screen.png 0 0 1280 720 0)" || fail "png_diff failed"
[ "$differing" -eq 0 ] || fail "the X screen differs from what the editor drew in $differing pixels"
probe screen.png 260 110 820 530 --not-blank
echo "ok"
