# File > Import thesis folder...: the dialog marks thesis folders, picking one and Import
# opens it as an untitled document, and Save As writes it as a project file.
source "$(dirname "$0")/lib.sh"
SAMPLE="$REPO/samples/5dof/5dof.gac.json"
mkdir -p "$WORK/projects/walker" "$WORK/projects/empty"
cp "$REPO"/samples/5dof/*.xml "$WORK/projects/walker/"
cat >"$WORK/import.txt" <<SCRIPT
click File
click Import thesis folder...
frames 2
screenshot $WORK/dialog.png
click walker
click Import
frames 2
key ctrl+s
frames 2
type $WORK/walker.gac.json
click Save
frames 2
SCRIPT
(cd "$WORK/projects" && expect_success --script "$WORK/import.txt" --dump-state "$WORK/imported.json")
expect_json "$WORK/imported.json" .body_count "$(jq '.structure.bodies | length' "$SAMPLE")"
expect_json "$WORK/imported.json" .hinge_count "$(jq '.structure.hinges | length' "$SAMPLE")"
expect_json "$WORK/imported.json" .key_pose_count "$(jq '.task.key_poses | length' "$SAMPLE")"
expect_json "$WORK/imported.json" .document_path "$WORK/walker.gac.json"
expect_json "$WORK/imported.json" .dirty false
[ "$(jq '.structure.hinges | length' "$WORK/walker.gac.json")" -eq "$(jq '.structure.hinges | length' "$SAMPLE")" ] ||
  fail "the saved project lacks the imported hinges"
# The dialog (640x460, centred) is open: its file list (child background) fills the middle.
probe "$WORK/dialog.png" 340 280 940 500 --colour 30 32 36 6 0.5
echo "ok"
