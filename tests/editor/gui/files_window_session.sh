# The window comes back as it was (issue 13): its size and place and which panels are open are
# kept in the config folder's imgui.ini ([GAC][Session]) by a person's session; a place that is
# on no screen any more (a second screen unplugged) moves the window onto the screen.
source "$(dirname "$0")/lib.sh"
mkdir -p "$WORK/xdg" "$WORK/home" "$WORK/cwd"
INI="$WORK/xdg/gac/imgui.ini"

# A person's session in a 1000x600 window: quitting keeps its size.
interactive "" --size 1000x600
[ -f "$INI" ] || fail "no $INI after an interactive session"
grep -A12 '^\[GAC\]\[Session\]' "$INI" | grep -q '^Window=[0-9-]*,[0-9-]*,1000,600$' ||
  fail "imgui.ini does not keep the window's size: $(cat "$INI")"

# The next session (no --size) opens at that size, where it was, with the panels as they were.
sed -i 's/^Timeline=1$/Timeline=0/' "$INI"
interactive "" --dump-state "$WORK/second.json"
[ "$(json_value "$WORK/second.json" .layout.window_width)" = 1000 ] || fail "the window is not 1000 wide again: $(jq .layout "$WORK/second.json")"
[ "$(json_value "$WORK/second.json" .layout.window_height)" = 600 ] || fail "the window is not 600 high again"
[ "$(json_value "$WORK/second.json" .layout.show_timeline)" = false ] || fail "the timeline hidden in the last session is shown"
grep -q '^Timeline=0$' "$INI" || fail "the hidden timeline was not kept"

# Left on a screen that is gone: the window comes back onto the 1280x720 screen.
sed -i 's/^Window=.*/Window=3000,2000,1000,600/' "$INI"
interactive "" --dump-state "$WORK/third.json"
jq -e '.layout | .window_x >= 0 and .window_y >= 0 and .window_x + .window_width <= 1280 and
       .window_y + .window_height <= 720 and .window_width == 1000' "$WORK/third.json" >/dev/null ||
  fail "the window was not moved onto the screen: $(jq -c .layout "$WORK/third.json")"
echo "ok"
