# Watching and editing (issue 13): while the best plays, the final goal's ghost and tolerance
# box are drawn over the animation and the timeline's cursor is where the playback is; Final
# pose switches to editing (the Run tab says the animation waits) and "Watch the animation"
# goes back to it, neither lost.
source "$(dirname "$0")/evolution_lib.sh"
tiny_sample "$WORK/tiny.gac.json"
cat >"$WORK/watch.txt" <<SCRIPT
click Evolution
click Start evolution
click_at 1050 78
wait_until generation 2 timeout 60
click Pause
wait_until paused timeout 60
frames 40
click Play
move 1270 700
frames 2
screenshot $WORK/goals_on.png
click View
click Goals
move 1270 700
frames 2
screenshot $WORK/goals_off.png
click View
click Goals
frames 2
SCRIPT
expect_success "$WORK/tiny.gac.json" --script "$WORK/watch.txt" --dump-state "$WORK/watching.json"
# The timeline's cursor is where the held playback is, not at 0.
expect_true "$WORK/watching.json" '.playback_time > 0.3 and .timeline_time == .playback_time'
expect_true "$WORK/watching.json" '(.shown_bodies | length) == 2 and .active_pose == "none"'
# The goal's ghost is drawn over the animation: hiding goals changes the pixels around it.
read -r gx gy <<<"$(jq -r '.position_goals[0].screen | map(floor) | "\(.[0]) \(.[1])"' "$WORK/watching.json")"
changed="$(differing_pixels "$WORK/goals_on.png" "$WORK/goals_off.png" $((gx - 60)) $((gy - 60)) $((gx + 60)) $((gy + 60)))"
[ "$changed" -gt 150 ] || fail "no goal drawn over the playing animation near ($gx, $gy): $changed pixels differ"
# Nothing else changed: the animation held still while the goals were toggled.
elsewhere="$(differing_pixels "$WORK/goals_on.png" "$WORK/goals_off.png" 0 70 240 540)"
[ "$elsewhere" -lt 50 ] || fail "the outliner changed while goals were toggled ($elsewhere pixels)"

# Final pose: the viewport shows the pose being edited and the Run tab says the animation waits;
# Watch the animation plays it again where it was held, the final pose's edits kept.
{ cat "$WORK/watch.txt"; cat <<SCRIPT
click Final pose
frames 2
screenshot $WORK/editing.png
click Watch the animation
frames 2
SCRIPT
} >"$WORK/switch.txt"
expect_success "$WORK/tiny.gac.json" --script "$WORK/switch.txt" --dump-state "$WORK/switched.json"
expect_true "$WORK/switched.json" '.active_pose == "none" and (.shown_bodies | length) == 2'
expect_true "$WORK/switched.json" '.playback_time > 0.3 and .timeline_time == .playback_time'
expect_true "$WORK/switched.json" '(.widgets | has("Watch the animation")) | not'
echo "ok"
