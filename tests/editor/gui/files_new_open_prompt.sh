# New and Open over a modified document ask first too; Save on an untitled document
# goes through Save As and then carries on with what was asked (here: quitting).
source "$(dirname "$0")/lib.sh"
sample_documents

# Ctrl+N: Cancel keeps the document, Discard replaces it by an empty one.
printf 'click Add box\nkey ctrl+n\nclick Cancel\nframes 1\n' >"$WORK/new_cancel.txt"
expect_success "$DOC" --script "$WORK/new_cancel.txt" --dump-state "$WORK/new_cancel.json"
expect_json "$WORK/new_cancel.json" .document_path "$DOC"
expect_json "$WORK/new_cancel.json" .body_count $((BODIES + 1))
printf 'click Add box\nkey ctrl+n\nclick Discard\nframes 1\n' >"$WORK/new_discard.txt"
expect_success "$DOC" --script "$WORK/new_discard.txt" --dump-state "$WORK/new_discard.json"
expect_json "$WORK/new_discard.json" .document_path ""
expect_json "$WORK/new_discard.json" .body_count 0
cmp -s "$ORIGINAL" "$DOC" || fail "New + Discard changed the file"

# Ctrl+O, type the path, Open: asks; Save writes this one, then the other opens.
printf 'click Add box\nkey ctrl+o\nframes 2\ntype %s\nclick Open\nclick Save\nframes 2\n' "$OTHER" >"$WORK/open_save.txt"
expect_success "$DOC" --script "$WORK/open_save.txt" --dump-state "$WORK/open_save.json"
expect_json "$WORK/open_save.json" .document_path "$OTHER"
expect_json "$WORK/open_save.json" .dirty false
[ "$(jq '.structure.bodies | length' "$DOC")" -eq $((BODIES + 1)) ] || fail "Save before Open did not write the box"

# Untitled: Ctrl+Q, Save, the Save As dialog takes a typed name, then the editor quits.
printf 'click Add box\nkey ctrl+q\nclick Save\nframes 2\ntype %s\nclick Save\nframes 1\n' "$WORK/new.gac.json" >"$WORK/untitled.txt"
expect_success --script "$WORK/untitled.txt" --dump-state "$WORK/untitled.json"
[ -f "$WORK/new.gac.json" ] || fail "Save As from the prompt wrote nothing"
[ "$(jq '.structure.bodies | length' "$WORK/new.gac.json")" -eq 1 ] || fail "the saved document lacks the box"
expect_json "$WORK/untitled.json" .quit_requested true
expect_json "$WORK/untitled.json" .document_path "$WORK/new.gac.json"
echo "ok"
