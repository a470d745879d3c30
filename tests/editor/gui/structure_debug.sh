# Structure debug (thesis appendix B) by keys: F5 starts it limp, 3 drives the hinge,
# F4 saves the environment and F3 loads it back.
source "$(dirname "$0")/lib.sh"
cd "$WORK"
{ two_body_hinge_lines; cat <<SCRIPT
frames 1
key f5
frames 10
key 3
key 3
key 3
frames 60
key f4
frames 2
SCRIPT
} >"$WORK/script.txt"
expect_success --script "$WORK/script.txt" --screenshot "$WORK/debug.png" --dump-state "$WORK/dump.json"
expect_json "$WORK/dump.json" .structure_debug.running true
expect_json "$WORK/dump.json" .structure_debug.ragdoll false
expect_json "$WORK/dump.json" .structure_debug.motor_velocity 1.5
expect_true "$WORK/dump.json" '.structure_debug.joint_angles_rad[0] | . > 0.1 or . < -0.1'  # the jogged hinge turned
[ -s "$WORK/New_SDK_Physics_environment.cdb" ] || fail "F4 wrote no environment file"
probe "$WORK/debug.png" 260 110 900 530 --not-blank

# F3 loads the saved state as the start state: the hinge starts where F4 left it.
{ two_body_hinge_lines; cat <<SCRIPT
frames 1
key f5
key f5
key f3
frames 1
SCRIPT
} >"$WORK/load.txt"
expect_success --script "$WORK/load.txt" --dump-state "$WORK/load.json"
expect_true "$WORK/load.json" '.structure_debug.joint_angles_rad[0] | . > 0.1 or . < -0.1'  # F3 restored the angle
echo "ok"
