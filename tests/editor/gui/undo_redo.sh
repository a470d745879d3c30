# Undo and redo of a built character by the keyboard: Ctrl+Z, Ctrl+Shift+Z, Ctrl+Y.
source "$(dirname "$0")/lib.sh"
{ two_body_hinge_lines; cat <<SCRIPT
SCRIPT
} >"$WORK/build.txt"
{ cat "$WORK/build.txt"; echo "key ctrl+z"; echo "key ctrl+z"; echo "frames 1"; } >"$WORK/undo.txt"
expect_success --script "$WORK/undo.txt" --dump-state "$WORK/undo.json"
expect_json "$WORK/undo.json" .body_count 1
expect_json "$WORK/undo.json" .joint_count 0
expect_json "$WORK/undo.json" .redo_count 2
{ cat "$WORK/undo.txt"; echo "key ctrl+shift+z"; echo "frames 1"; } >"$WORK/redo1.txt"
expect_success --script "$WORK/redo1.txt" --dump-state "$WORK/redo1.json"
expect_json "$WORK/redo1.json" .body_count 2
expect_json "$WORK/redo1.json" .joint_count 0
{ cat "$WORK/redo1.txt"; echo "key ctrl+y"; echo "frames 1"; } >"$WORK/redo2.txt"
expect_success --script "$WORK/redo2.txt" --dump-state "$WORK/redo2.json"
expect_json "$WORK/redo2.json" .body_count 2
expect_json "$WORK/redo2.json" .joint_count 1
expect_json "$WORK/redo2.json" .undo_count 3
expect_json "$WORK/redo2.json" .redo_count 0
echo "ok"
