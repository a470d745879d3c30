# A frame repaints only what changed (editor/app/frame_painter.hpp): the same session played
# with --full-redraw (every pixel painted every frame) must give the same pixels at every
# screenshot, while the default repaints a small share of the window. The session changes
# the panels, the 3-D view and both at once: a selection, a menu over the viewport, a hover,
# an orbit drag, a zoom, structure debug (the ragdoll falls every frame) and its end.
source "$(dirname "$0")/lib.sh"
PNG_DIFF="$5"
cd "$WORK"
cp "$REPO/samples/15dof-humanoid/15dof-humanoid.gac.json" humanoid.gac.json
session() {  # session NAME: the script, its screenshots named NAME-N.png
  cat <<SCRIPT
frames 3
screenshot $WORK/$1-1.png
click torso
frames 2
screenshot $WORK/$1-2.png
click View
frames 2
screenshot $WORK/$1-3.png
key escape
move 700 300
frames 3
screenshot $WORK/$1-4.png
drag 560 200 700 260
wheel 2
frames 2
screenshot $WORK/$1-5.png
key f5
frames 20
screenshot $WORK/$1-6.png
key f5
frames 3
screenshot $WORK/$1-7.png
SCRIPT
}
session full >full.txt
session partial >partial.txt
expect_success humanoid.gac.json --script full.txt --full-redraw --frame-stats full-stats.json
expect_success humanoid.gac.json --script partial.txt --frame-stats partial-stats.json
for n in 1 2 3 4 5 6 7; do
  differing="$("$PNG_DIFF" "full-$n.png" "partial-$n.png" 0 0 1280 720 0)" || fail "png_diff failed on screenshot $n"
  [ "$differing" -eq 0 ] || fail "screenshot $n: $differing pixels differ from the full repaint"
done
probe partial-6.png 260 110 820 530 --not-blank
expect_true full-stats.json '.repainted_share == 1'
# Most frames of this session change the 3-D view or a label: well under half the window each.
expect_true partial-stats.json '.repainted_share < 0.5'
echo "ok"
