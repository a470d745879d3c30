# Sets the final pose by dragging the sphere in the viewport, saves, reopens the file and
# compares the two editors' view of the document.
source "$(dirname "$0")/lib.sh"
final_pose_scene "$WORK/before.json"
{ cat "$WORK/build.txt"; echo "drag $sx $sy $((sx + 120)) $((sy - 60))"; echo "frames 2";
  echo "save $WORK/saved.gac.json"; echo "frames 1"; } >"$WORK/drag.txt"
expect_success --script "$WORK/drag.txt" --screenshot "$WORK/drag.png" --dump-state "$WORK/after.json"
expect_json "$WORK/after.json" .position_goal_count 1
expect_json "$WORK/after.json" .active_pose final
expect_json "$WORK/after.json" .dirty false
expect_json "$WORK/after.json" '.position_goals[0].body' Sphere1
target="$(jq -c '.position_goals[0].target' "$WORK/after.json")"
start="$(body_field "$WORK/after.json" Sphere1 position)"
[ "$target" != null ] || fail "no target in the dump"
[ "$target" != "$start" ] || fail "the target ($target) did not move from the start ($start)"
# The translucent ghost is drawn where the sphere was dragged to (greenish tolerance box or ghost colour).
probe "$WORK/drag.png" $((sx + 90)) $((sy - 90)) $((sx + 150)) $((sy - 30)) --not-blank
[ -f "$WORK/saved.gac.json" ] || fail "save wrote nothing"

expect_success "$WORK/saved.gac.json" --frames 3 --dump-state "$WORK/reopened.json"
expect_json "$WORK/reopened.json" .dirty false
# Everything from the bodies to the key-poses must be the same after the round trip.
extract() { sed -n '/^  "bodies": \[/,/^  "camera": {/p' "$1" | grep -v '"screen"'; }
diff <(extract "$WORK/after.json") <(extract "$WORK/reopened.json") || fail "the reopened document differs"
echo "ok"
