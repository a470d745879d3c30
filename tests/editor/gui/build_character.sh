# Builds a box and a sphere joined by a hinge, by clicking the toolbar and outliner.
source "$(dirname "$0")/lib.sh"
{ two_body_hinge_lines; cat <<SCRIPT
click Sphere1
frames 2
SCRIPT
} >"$WORK/script.txt"
expect_success --script "$WORK/script.txt" --screenshot "$WORK/shot.png" --dump-state "$WORK/dump.json"
expect_json "$WORK/dump.json" .body_count 2
expect_json "$WORK/dump.json" .joint_count 1
expect_json "$WORK/dump.json" .hinge_count 1
expect_json "$WORK/dump.json" .selected_kind bodies
expect_json "$WORK/dump.json" '.hinges[0].body0' Box1
expect_json "$WORK/dump.json" '.hinges[0].body1' Sphere1
# The viewport is drawn, the blue box and the orange sphere where the dump says they are.
probe "$WORK/shot.png" 260 110 900 530 --not-blank
read -r bx by <<<"$(body_screen "$WORK/dump.json" Box1)"
read -r sx sy <<<"$(body_screen "$WORK/dump.json" Sphere1)"
probe "$WORK/shot.png" $((bx - 20)) $((by - 20)) $((bx + 5)) $((by + 20)) --colour 55 100 155 60 0.3
probe "$WORK/shot.png" $((sx - 15)) $((sy - 15)) $((sx + 15)) $((sy + 15)) --colour 215 125 55 50 0.3
# The selected sphere carries the orange selection outline somewhere around it.
probe "$WORK/shot.png" $((sx - 60)) $((sy - 60)) $((sx + 60)) $((sy + 60)) --colour 255 158 25 30 0.002
# The panels are there: the outliner lists both bodies on a dark background.
probe "$WORK/shot.png" 0 70 245 300 --not-blank
echo "ok"
