# A new user's first evolution (issue 13): a new document, two boxes, a hinge between them, the
# final pose with the second box dragged about 2.7 units along the ground, Start evolution. The
# run must end at its generation limit or with its best below the final error it claims as good
# (never "good" at 20 % error because the fitness is scaled by the standardising distance 10),
# and the Run tab and the status bar say why it ended.
source "$(dirname "$0")/evolution_lib.sh"
cat >"$WORK/build.txt" <<SCRIPT
click Add box
click Add box
click Box1
ctrl+click Box2
click Add hinge
click Final pose
frames 2
SCRIPT
expect_success --script "$WORK/build.txt" --dump-state "$WORK/built.json"
# The boxes stand side by side on the ground: dragging Box2 away from Box1 on the screen by 2.7
# times the pixels per unit between them moves it about 2.7 units along the ground.
read -r x1 y1 <<<"$(body_screen "$WORK/built.json" Box1)"
read -r x2 y2 <<<"$(body_screen "$WORK/built.json" Box2)"
apart="$(jq '[.bodies[] | select(.name == "Box1" or .name == "Box2") | .position] | ((.[0][0] - .[1][0]) * (.[0][0] - .[1][0]) + (.[0][2] - .[1][2]) * (.[0][2] - .[1][2])) | sqrt' "$WORK/built.json")"
read -r dx dy <<<"$(awk -v a="$x1" -v b="$y1" -v c="$x2" -v d="$y2" -v w="$apart" 'BEGIN { printf "%d %d", 2.7 * (c - a) / w, 2.7 * (d - b) / w }')"
[ "${dx#-}" -gt 20 ] || fail "cannot tell the viewport's scale from the boxes ($x1,$y1 and $x2,$y2, $apart apart)"
# moved DUMP: how far the final pose's target of Box2 is from Box2, along the ground.
moved() {
  jq '(.position_goals[0].target) as $t | (.bodies[] | select(.name == "Box2") | .position) as $p |
    (($t[0] - $p[0]) * ($t[0] - $p[0]) + ($t[2] - $p[2]) * ($t[2] - $p[2])) | sqrt' "$1"
}
# The drag's plane is the ground, the boxes' centres are above it: one trial drag gives the scale.
{ cat "$WORK/build.txt"; echo "drag $x2 $y2 $((x2 + dx)) $((y2 + dy))"; echo "frames 2"; } >"$WORK/trial.txt"
expect_success --script "$WORK/trial.txt" --dump-state "$WORK/trial.json"
read -r dx dy <<<"$(awk -v x="$dx" -v y="$dy" -v m="$(moved "$WORK/trial.json")" 'BEGIN { printf "%d %d", x * 2.7 / m, y * 2.7 / m }')"

cat >"$WORK/evolve.txt" <<SCRIPT
$(cat "$WORK/build.txt")
drag $x2 $y2 $((x2 + dx)) $((y2 + dy))
frames 2
click Evolution
click Settings
frames 2
ctrl+click Individuals
key ctrl+a
type 24
key enter
ctrl+click Generations
key ctrl+a
type 12
key enter
frames 2
click Run
click Start evolution
wait_until stopped timeout 600
frames 3
screenshot $WORK/ended.png
SCRIPT
expect_success --script "$WORK/evolve.txt" --dump-state "$WORK/dump.json"
# The task asks for about 2.7 units along the ground.
distance="$(moved "$WORK/dump.json")"
awk -v d="$distance" 'BEGIN { exit !(d > 2.4 && d < 3.0) }' || fail "the final pose moved Box2 by $distance, not about 2.7 units"
expect_true "$WORK/dump.json" '.evolution_state == "finished" and (.best_error_percent | type) == "number"'
# Ended at its limit, or good by the final error it claims (the new document's 1 %).
expect_true "$WORK/dump.json" '(.end_reason == "generation_limit" and .generation == 12) or
  (.end_reason == "good_error" and .best_error_percent <= 1 and .generation < 12)'
# summary.json of the run directory says the same error and that the run was not cut short.
run="$(json_value "$WORK/dump.json" .run_directory)"
expect_true "$run/summary.json" "(.final_error_percent - $(json_value "$WORK/dump.json" .best_error_percent) | fabs) < 1e-6 and .interrupted == false"
# The Run tab shows the reason with the error, and the status bar no longer says "started".
expect_true "$WORK/dump.json" '.end_text | test("final error [0-9.e+-]+ %")'
expect_true "$WORK/dump.json" '.status_message | startswith("Evolution ended: ")'
read -r ex0 ey0 ex1 ey1 <<<"$(jq -r '.widgets["Run ended"] | map(floor) | join(" ")' "$WORK/dump.json")"
probe "$WORK/ended.png" "$ex0" "$ey0" "$ex1" "$ey1" --not-blank
echo "ok: $(json_value "$WORK/dump.json" .end_text)"
