# Save As onto an existing file asks "Replace?": Cancel goes back to the dialog and
# leaves the file alone, Replace writes it and the document becomes that file.
source "$(dirname "$0")/lib.sh"
sample_documents
cp "$OTHER" "$WORK/existing.gac.json"
cat >"$WORK/replace.txt" <<SCRIPT
click Add box
key ctrl+shift+s
frames 2
type $WORK/existing.gac.json
click Save
frames 2
screenshot $WORK/replace.png
click Cancel
frames 2
SCRIPT
expect_success "$DOC" --script "$WORK/replace.txt" --dump-state "$WORK/replace_cancel.json"
cmp -s "$OTHER" "$WORK/existing.gac.json" || fail "Cancel in Replace? wrote the file"
expect_json "$WORK/replace_cancel.json" .document_path "$DOC"
probe "$WORK/replace.png" 560 345 720 370 --colour 38 40 45 3 0.4  # the question over the dialog
printf 'click Save\nframes 2\nclick Replace\nframes 2\n' >>"$WORK/replace.txt"
expect_success "$DOC" --script "$WORK/replace.txt" --dump-state "$WORK/replaced.json"
[ "$(jq '.structure.bodies | length' "$WORK/existing.gac.json")" -eq $((BODIES + 1)) ] || fail "Replace did not write the file"
expect_json "$WORK/replaced.json" .document_path "$WORK/existing.gac.json"
expect_json "$WORK/replaced.json" .dirty false
cmp -s "$ORIGINAL" "$DOC" || fail "Save As wrote the old file"
echo "ok"
