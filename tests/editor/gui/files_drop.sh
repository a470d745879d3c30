# Dropping onto the window (a script's `drop` takes GLFW's drop path): a project file
# opens after the unsaved-changes prompt, a thesis folder is imported, and a broken file
# shows its FILE:LINE problem while the open document stays as it was.
source "$(dirname "$0")/lib.sh"
DOC="$WORK/doc.gac.json" OTHER="$WORK/other.gac.json"
cp "$REPO/samples/1dof/1dof.gac.json" "$DOC"
cp "$REPO/samples/3dof/3dof.gac.json" "$OTHER"
bodies() { jq '.structure.bodies | length' "$1"; }

# A modified document: the drop asks; Discard opens the dropped file, the old file is untouched.
printf 'click Add box\ndrop %s\nframes 2\nclick Discard\nframes 2\n' "$OTHER" >"$WORK/drop.txt"
expect_success "$DOC" --script "$WORK/drop.txt" --dump-state "$WORK/drop.json"
expect_json "$WORK/drop.json" .document_path "$OTHER"
expect_json "$WORK/drop.json" .body_count "$(bodies "$OTHER")"
expect_json "$WORK/drop.json" .dirty false
cmp -s "$REPO/samples/1dof/1dof.gac.json" "$DOC" || fail "the dropped-over document was written"

# A thesis folder (XML only) is imported as an untitled document.
mkdir -p "$WORK/walker"
cp "$REPO"/samples/3dof/*.xml "$WORK/walker/"
printf 'drop %s\nframes 2\n' "$WORK/walker" >"$WORK/folder.txt"
expect_success "$DOC" --script "$WORK/folder.txt" --dump-state "$WORK/folder.json"
expect_json "$WORK/folder.json" .document_path ""
expect_json "$WORK/folder.json" .body_count "$(bodies "$OTHER")"
expect_json "$WORK/folder.json" .hinge_count "$(jq '.structure.hinges | length' "$OTHER")"
expect_json "$WORK/folder.json" .error_message ""

# A broken file: its FILE:LINE message in the Problem dialog, the document intact.
printf '{\n  "format_version": 1,\n  "name": oops\n}\n' >"$WORK/broken.gac.json"
printf 'click Add box\ndrop %s\nclick Discard\nframes 3\nscreenshot %s\n' "$WORK/broken.gac.json" "$WORK/broken.png" >"$WORK/broken.txt"
expect_success "$DOC" --script "$WORK/broken.txt" --dump-state "$WORK/broken.json"
json_value "$WORK/broken.json" .error_message | grep -q "$WORK/broken.gac.json:3" ||
  fail "the message does not name broken.gac.json:3: $(json_value "$WORK/broken.json" .error_message)"
expect_json "$WORK/broken.json" .document_path "$DOC"
expect_json "$WORK/broken.json" .body_count $(($(bodies "$DOC") + 1))
probe "$WORK/broken.png" 480 330 800 380 --colour 38 40 45 3 0.5  # the Problem dialog
echo "ok"
