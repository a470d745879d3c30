# A new user turns a hand-made biped into a walker from the inspector alone: the gait
# controller with mirrored legs paired by name and balance feedback, then the fall check
# (the torso upright, only the feet on the ground, the animation ending at a fall, the
# penalty per fallen check), and values each genome at a second physics step too (robust
# valuation). The saved file says so, gac validate accepts it, gac info counts the gait
# genome, and gac evolve runs it.
source "$(dirname "$0")/lib.sh"
GAC="$6"
cat >"$WORK/biped.gac.json" <<'JSON'
{
  "format_version": 1,
  "structure": {
    "bodies": [
      {"name": "Torso", "position": [0, 2.3, 0], "half_extents": [0.5, 0.3, 0.3]},
      {"name": "LeftLeg", "position": [0.3, 1.0, 0], "half_extents": [0.15, 1.0, 0.15]},
      {"name": "RightLeg", "position": [-0.3, 1.0, 0], "half_extents": [0.15, 1.0, 0.15]}
    ],
    "hinges": [
      {"name": "LeftHip", "body0": "Torso", "body1": "LeftLeg", "anchor": [0.3, 2.0, 0], "axis": [1, 0, 0],
       "limit_low_deg": -60, "limit_high_deg": 90},
      {"name": "RightHip", "body0": "Torso", "body1": "RightLeg", "anchor": [-0.3, 2.0, 0], "axis": [1, 0, 0],
       "limit_low_deg": -60, "limit_high_deg": 90}
    ]
  },
  "task": {"controlled_joints": ["LeftHip", "RightHip"],
           "body_position_goals": [{"body": "Torso", "target": [0, 0, 2]}]}
}
JSON
type_into() {  # type_into LABEL VALUE: the script lines that type VALUE into a field
  printf 'ctrl+click %s\nkey ctrl+a\ntype %s\nkey enter\n' "$1" "$2"
}

cat >"$WORK/controller.txt" <<EOF_SCRIPT
click Controller
click Gait: one rhythm, closed loop
frames 2
click Balance feedback
frames 2
click roll
frames 2
click com offset
frames 2
click Pair left and right by name
frames 2
move 1080 450
wheel -5
frames 2
click Stance and swing legs
frames 2
screenshot $WORK/controller.png
wheel 10
frames 2
click Controller
frames 2
click Fall check
frames 2
click Add upright requirement
frames 2
$(type_into "Max tilt (deg)" 25)
click Only the feet touch the ground
frames 2
click Foot LeftLeg
click Foot RightLeg
click End the animation at a fall
$(type_into "Penalty per fallen check" 0.02)
frames 2
screenshot $WORK/fall.png
click Fall check
frames 2
click Scene and physics
frames 2
click Add robust step
frames 2
$(type_into "Robust step 1 (s)" 0.005)
frames 2
screenshot $WORK/scene.png
save $WORK/walker.gac.json
EOF_SCRIPT
expect_success "$WORK/biped.gac.json" --script "$WORK/controller.txt" --dump-state "$WORK/state.json"
saved="$WORK/walker.gac.json"
[ -f "$saved" ] || fail "the script did not save $saved"
expect_json "$saved" '.task.controller.kind' gait
expect_json "$saved" '.task.controller.mirrored | tostring' '[{"left":"LeftHip","right":"RightHip"}]'
expect_json "$saved" '.task.controller.balance.body' Torso
expect_json "$saved" '.task.controller.balance.signals | tostring' '["pitch","pitch_rate","speed_error","roll","com_offset"]'
expect_json "$saved" '.task.controller.balance.by_leg' true
expect_json "$saved" '.task.upright | tostring' '[{"body":"Torso","max_tilt_deg":25,"min_height":0}]'
expect_json "$saved" '.task.only_feet_touch_ground' true
expect_json "$saved" '.task.foot_bodies | tostring' '["LeftLeg","RightLeg"]'
expect_json "$saved" '.task.end_when_fallen' true
expect_json "$saved" '.task.fall_penalty_per_violation' 0.02
expect_json "$saved" '.scene.robust_steps | tostring' '[0.005]'

"$GAC" validate "$saved" >"$WORK/validate.txt" 2>&1 || { cat "$WORK/validate.txt"; fail "gac validate refused the walker"; }
# One frequency, the left hip's amplitude, offset and phase, and 5 balance gains.
"$GAC" info "$saved" >"$WORK/info.txt"
grep -Eq "^genome length: +9 " "$WORK/info.txt" || { cat "$WORK/info.txt"; fail "gac info does not count the gait genome of 9 genes"; }
"$GAC" evolve "$saved" --out "$WORK/run" --generations 2 --population 10 --threads 1 --quiet ||
  fail "gac evolve failed on the walker"
jq -e '.best_terms | has("fall_penalty")' "$WORK/run/summary.json" >/dev/null || fail "the run has no fall penalty term"
echo "ok"
