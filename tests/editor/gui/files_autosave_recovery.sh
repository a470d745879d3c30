# Autosave and crash recovery: a modified document is autosaved to the config folder's
# recovery file (never over the document); after the editor is killed, opening the
# document offers the autosave, Recover brings the edits back, and saving removes it.
source "$(dirname "$0")/lib.sh"
CONFIG="$WORK/config"
DOC="$WORK/doc.gac.json"
cp "$REPO/samples/1dof/1dof.gac.json" "$DOC"
cp "$DOC" "$WORK/original.gac.json"
printf 'click Add box\nclick Add sphere\nframes 40\n' >"$WORK/edit.txt"

# What the edits give, for comparison (no config folder: nothing is autosaved).
expect_success "$DOC" --script "$WORK/edit.txt" --dump-state "$WORK/edited.json"

# The same edits, then the editor hangs on and is killed once the autosave is there
# (interval 0.5 s of script time: 30 frames).
{ cat "$WORK/edit.txt"; echo "frames 100000"; } >"$WORK/edit_and_wait.txt"
xvfb-run -a -n $((100 + RANDOM % 800)) -s "-screen 0 1280x720x24" \
  bash -c 'echo $$ >"$1/editor.pid"; exec "$2" "$3" --script "$1/edit_and_wait.txt" --config-dir "$1/config" --autosave-seconds 0.5' \
  _ "$WORK" "$EDITOR" "$DOC" 2>"$WORK/killed_stderr.txt" &
runner=$!
for _ in $(seq 200); do
  compgen -G "$CONFIG/recovery/doc-*.gac.json" >/dev/null && break
  sleep 0.1
done
recovery="$(compgen -G "$CONFIG/recovery/doc-*.gac.json" || true)"
sleep 0.5  # (the next autosave, of the same content, may be under way: let it land)
kill -KILL "$(cat "$WORK/editor.pid")" 2>/dev/null || true
wait "$runner" || true
[ -n "$recovery" ] || fail "no recovery file appeared in $CONFIG/recovery: $(cat "$WORK/killed_stderr.txt")"
cmp -s "$WORK/original.gac.json" "$DOC" || fail "the autosave wrote over the document"
[ "$(jq '.structure.bodies | length' "$recovery")" -eq "$(json_value "$WORK/edited.json" .body_count)" ] ||
  fail "the recovery file does not hold the edits"

# Reopening offers it; Recover restores the edits (the document still untouched), Ctrl+S
# saves them and removes the recovery file.
printf 'frames 2\nscreenshot %s\nclick Recover\nframes 2\nkey ctrl+s\nframes 2\n' "$WORK/offer.png" >"$WORK/recover.txt"
expect_success "$DOC" --script "$WORK/recover.txt" --config-dir "$CONFIG" --dump-state "$WORK/recovered.json"
probe "$WORK/offer.png" 480 330 800 380 --colour 38 40 45 3 0.5  # the offer dialog
expect_json "$WORK/recovered.json" .dirty false
expect_json "$WORK/recovered.json" .document_path "$DOC"
expect_json "$WORK/recovered.json" .recovery_offered ""
extract() { jq -c '[.bodies[] | del(.screen)], .hinges, .key_poses' "$1"; }
diff <(extract "$WORK/edited.json") <(extract "$WORK/recovered.json") || fail "the recovered document differs from the edited one"
[ "$(jq '.structure.bodies | length' "$DOC")" -eq "$(json_value "$WORK/edited.json" .body_count)" ] || fail "the save lacks the recovered edits"
[ ! -e "$recovery" ] || fail "saving left the recovery file"

# A recovery file older than the document (saved since by another program) is not offered.
cp "$DOC" "$recovery"
touch -d '-1 hour' "$recovery"
expect_success "$DOC" --frames 2 --config-dir "$CONFIG" --dump-state "$WORK/stale.json"
expect_json "$WORK/stale.json" .recovery_offered ""
[ -e "$recovery" ] || fail "an older recovery file was deleted without asking"
# Discard autosave deletes a newer one.
touch "$recovery"
printf 'frames 1\nclick Discard autosave\nframes 1\n' >"$WORK/discard.txt"
expect_success "$DOC" --script "$WORK/discard.txt" --config-dir "$CONFIG" --dump-state "$WORK/discarded.json"
[ ! -e "$recovery" ] || fail "Discard autosave left the recovery file"
expect_json "$WORK/discarded.json" .dirty false
echo "ok"
