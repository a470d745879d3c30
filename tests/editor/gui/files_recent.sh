# Recent files: kept across sessions in the config folder, most recent first, without
# duplicates; opened from File > Open Recent by script; a missing one is reported and
# dropped. Scripted runs without --config-dir read and write no user files at all.
source "$(dirname "$0")/lib.sh"
CONFIG="$WORK/config"
mkdir -p "$WORK/docs"
cp "$REPO/samples/1dof/1dof.gac.json" "$WORK/docs/a.gac.json"
cp "$REPO/samples/3dof/3dof.gac.json" "$WORK/docs/b.gac.json"
A="$WORK/docs/a.gac.json" B="$WORK/docs/b.gac.json"

expect_success "$A" --frames 2 --config-dir "$CONFIG"
expect_success "$B" --frames 2 --config-dir "$CONFIG"
expect_success "$A" --frames 2 --config-dir "$CONFIG" --dump-state "$WORK/third.json"
[ "$(cat "$CONFIG/recent-files.txt")" = "$(printf '%s\n%s' "$A" "$B")" ] ||
  fail "recent-files.txt is not a then b: $(cat "$CONFIG/recent-files.txt")"
expect_json "$WORK/third.json" '.recent_files | join(",")' "$A,$B"

# File > Open Recent > b.gac.json, from a new document.
printf 'click File\nclick Open Recent\nclick b.gac.json\nframes 2\n' >"$WORK/open_recent.txt"
expect_success --script "$WORK/open_recent.txt" --config-dir "$CONFIG" --dump-state "$WORK/opened.json"
expect_json "$WORK/opened.json" .document_path "$B"
expect_json "$WORK/opened.json" '.recent_files | join(",")' "$B,$A"
expect_json "$WORK/opened.json" .body_count "$(jq ".structure.bodies | length" "$B")"

# A recent file that was deleted: a message naming it, the list loses it, the document stays.
rm "$A"
printf 'click File\nclick Open Recent\nclick %s\nframes 3\nscreenshot %s\n' "$A" "$WORK/missing.png" >"$WORK/missing.txt"
expect_success "$B" --script "$WORK/missing.txt" --config-dir "$CONFIG" --dump-state "$WORK/missing.json"
json_value "$WORK/missing.json" .error_message | grep -q "^Cannot open $A:" || fail "the message does not name $A"
json_value "$WORK/missing.json" .error_message | grep -q "no longer exists" || fail "the message does not say why"
expect_json "$WORK/missing.json" '.recent_files | join(",")' "$B"
expect_json "$WORK/missing.json" .document_path "$B"
[ "$(cat "$CONFIG/recent-files.txt")" = "$B" ] || fail "the missing file is still stored"
# The "Problem" dialog is drawn in the middle of the window.
probe "$WORK/missing.png" 480 330 800 380 --colour 38 40 45 3 0.5

# A long status message ("Opened PATH ...") stops short of the file name on the right:
# the last 160 pixels of the status bar hold only the (grey) file name, no bright text.
LONG="$WORK/a-folder-with-a-rather-long-name-that-fills-the-status-bar/and-one-more-level"
mkdir -p "$LONG"
cp "$B" "$LONG/b.gac.json"
expect_success "$LONG/b.gac.json" --frames 3 --screenshot "$WORK/long.png"
probe "$WORK/long.png" 1108 696 1268 716 --not-blank --absent 222 224 228 40

# No --config-dir: a scripted run reads and writes nothing under XDG_CONFIG_HOME or HOME.
mkdir -p "$WORK/xdg/gac" "$WORK/home"
echo "/users/own/file.gac.json" >"$WORK/xdg/gac/recent-files.txt"
XDG_CONFIG_HOME="$WORK/xdg" HOME="$WORK/home" expect_success "$B" --frames 2 --dump-state "$WORK/isolated.json"
expect_json "$WORK/isolated.json" '.recent_files | join(",")' "$B"  # this session's only
[ "$(cat "$WORK/xdg/gac/recent-files.txt")" = "/users/own/file.gac.json" ] || fail "a scripted run changed the user's recent files"
[ -z "$(ls -A "$WORK/home")" ] || fail "a scripted run wrote into HOME: $(ls -A "$WORK/home")"
echo "ok"
