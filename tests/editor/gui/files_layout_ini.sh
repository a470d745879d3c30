# The window layout (imgui.ini: panel sizes) persists in the user config folder for a
# person's sessions, and is never read or written by scripted test runs.
source "$(dirname "$0")/lib.sh"
XDG="$WORK/xdg" FAKE_HOME="$WORK/home" CWD="$WORK/cwd"
mkdir -p "$XDG" "$FAKE_HOME" "$CWD" "$WORK/config"
INI="$XDG/gac/imgui.ini"
# near WIDTH TARGET: within 4 pixels.
near() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a - b <= 4 && b - a <= 4) }'; }

# A scripted run: dragging the outliner's right edge resizes it, and no imgui.ini appears.
printf 'frames 2\ndrag 248 400 330 400\nframes 2\n' >"$WORK/resize.txt"
(cd "$CWD" && XDG_CONFIG_HOME="$XDG" HOME="$FAKE_HOME" expect_success --script "$WORK/resize.txt" \
  --config-dir "$WORK/config" --dump-state "$WORK/scripted.json")
width="$(json_value "$WORK/scripted.json" .layout.outliner_width)"
near "$width" 330 || fail "the outliner is $width pixels wide after the drag, expected about 330"
found="$(find "$CWD" "$WORK/config" "$XDG" "$FAKE_HOME" -name 'imgui.ini*')"
[ -z "$found" ] || fail "a scripted run wrote $found"

# A person widens the outliner and quits: the layout is kept in XDG_CONFIG_HOME/gac.
interactive "move:248,400 down move:280,400 move:310,400 move:330,400 up"
[ -f "$INI" ] || fail "no $INI after an interactive session"
grep -A3 '^\[Window\]\[Outliner\]' "$INI" | grep -q '^Size=3[23][0-9],' || fail "imgui.ini lacks the outliner's new size: $(cat "$INI")"
found="$(find "$CWD" "$FAKE_HOME" -name 'imgui.ini*')"
[ -z "$found" ] || fail "the layout went to $found instead of the config folder"

# The next session starts with that layout; the file it opens goes to the recent files there.
cp "$REPO/samples/1dof/1dof.gac.json" "$WORK/doc.gac.json"
interactive "" "$WORK/doc.gac.json" --dump-state "$WORK/second.json"
width="$(json_value "$WORK/second.json" .layout.outliner_width)"
near "$width" 330 || fail "the next session's outliner is $width pixels wide, expected about 330"
[ "$(cat "$XDG/gac/recent-files.txt")" = "$WORK/doc.gac.json" ] || fail "the session's recent files are not in $XDG/gac"

# A scripted run with the same XDG_CONFIG_HOME neither reads nor changes it.
cp "$INI" "$WORK/ini_before"
(cd "$CWD" && XDG_CONFIG_HOME="$XDG" HOME="$FAKE_HOME" expect_success --frames 3 --dump-state "$WORK/ignored.json")
near "$(json_value "$WORK/ignored.json" .layout.outliner_width)" 250 || fail "a scripted run used the person's layout"
cmp -s "$INI" "$WORK/ini_before" || fail "a scripted run changed imgui.ini"
echo "ok"

