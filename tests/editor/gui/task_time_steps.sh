# A user cuts the animation into two time steps from the Task inspector: "Add time step"
# adds a row, typing sets its duration, and the saved file has both steps (each controlled
# hinge then gets a sinusoid per step: gac info counts twice the genes).
source "$(dirname "$0")/lib.sh"
GAC="$6"
# One leg on a box, its hip driven, the torso asked 2 units forward.
jq -n '{format_version: 1,
        structure: {bodies: [{name: "Torso", position: [0, 2.3, 0], half_extents: [0.5, 0.3, 0.3]},
                             {name: "LeftLeg", position: [0.3, 1.0, 0], half_extents: [0.15, 1.0, 0.15]}],
                    hinges: [{name: "LeftHip", body0: "Torso", body1: "LeftLeg", anchor: [0.3, 2.0, 0], axis: [1, 0, 0]}]},
        task: {controlled_joints: ["LeftHip"], body_position_goals: [{body: "Torso", target: [0, 0, 2]}]}}' \
  >"$WORK/biped.gac.json"
cat >"$WORK/steps.txt" <<EOF_SCRIPT
click Task and goals
frames 2
click Add time step
frames 2
ctrl+click Step 2 (s)
key ctrl+a
type 1.5
key enter
frames 2
screenshot $WORK/steps.png
save $WORK/steps.gac.json
EOF_SCRIPT
expect_success "$WORK/biped.gac.json" --script "$WORK/steps.txt"
expect_json "$WORK/steps.gac.json" '.task.time_steps | tostring' '[5,1.5]'
"$GAC" info "$WORK/steps.gac.json" >"$WORK/info.txt"
grep -Eq "^genome length: +6 " "$WORK/info.txt" || { cat "$WORK/info.txt"; fail "gac info does not count 2 steps x 3 genes"; }
echo "ok"
