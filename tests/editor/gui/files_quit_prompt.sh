# Quitting a modified document (Ctrl+Q or the window's close button) asks first: Save
# writes the file and quits, Discard quits leaving the file as it was, Cancel keeps
# editing. A document without changes quits at once.
source "$(dirname "$0")/lib.sh"
sample_documents
bodies_on_disk() { jq '.structure.bodies | length' "$DOC"; }

# Save: the file gets the new box, the editor quits.
cp "$ORIGINAL" "$DOC"
printf 'click Add box\nkey ctrl+q\nframes 2\nscreenshot %s\nclick Save\n' "$WORK/prompt.png" >"$WORK/save.txt"
expect_success "$DOC" --script "$WORK/save.txt" --dump-state "$WORK/save.json"
expect_json "$WORK/save.json" .quit_requested true
expect_json "$WORK/save.json" .dirty false
[ "$(bodies_on_disk)" -eq $((BODIES + 1)) ] || fail "Save did not write the new box ($(bodies_on_disk) bodies on disk)"
# The prompt (popup background colour) is drawn in the middle of the window.
probe "$WORK/prompt.png" 470 335 810 380 --colour 38 40 45 3 0.5

# Discard: the file is untouched, the editor quits.
cp "$ORIGINAL" "$DOC"
printf 'click Add box\nkey ctrl+q\nclick Discard\n' >"$WORK/discard.txt"
expect_success "$DOC" --script "$WORK/discard.txt" --dump-state "$WORK/discard.json"
expect_json "$WORK/discard.json" .quit_requested true
cmp -s "$ORIGINAL" "$DOC" || fail "Discard changed the file"

# Cancel: the editor stays; the next edit happens; nothing is written.
printf 'click Add box\nkey ctrl+q\nclick Cancel\nclick Add sphere\nframes 1\n' >"$WORK/cancel.txt"
expect_success "$DOC" --script "$WORK/cancel.txt" --dump-state "$WORK/cancel.json"
expect_json "$WORK/cancel.json" .quit_requested false
expect_json "$WORK/cancel.json" .body_count $((BODIES + 2))
cmp -s "$ORIGINAL" "$DOC" || fail "Cancel changed the file"

# The window's close button asks the same question.
printf 'click Add box\nclose\nclick Discard\n' >"$WORK/close.txt"
expect_success "$DOC" --script "$WORK/close.txt" --dump-state "$WORK/close.json"
expect_json "$WORK/close.json" .quit_requested true
cmp -s "$ORIGINAL" "$DOC" || fail "closing the window changed the file"

# Nothing changed: Ctrl+Q quits without asking (the Add box after it never runs).
printf 'key ctrl+q\nframes 2\nclick Add box\n' >"$WORK/clean.txt"
expect_success "$DOC" --script "$WORK/clean.txt" --dump-state "$WORK/clean.json"
expect_json "$WORK/clean.json" .quit_requested true
expect_json "$WORK/clean.json" .body_count "$BODIES"
echo "ok"
