# Structure debug (thesis appendix B) by keys: F5 starts it limp, 3 drives the hinge,
# F4 saves the environment and F3 loads it back.
source "$(dirname "$0")/lib.sh"
cd "$WORK"
cat >"$WORK/script.txt" <<SCRIPT
click Add box
click Add sphere
click Box1
ctrl+click Sphere1
click Add hinge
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
expect_success --script "$WORK/script.txt" --screenshot "$WORK/debug.png" --dump-state "$WORK/dump.json"
section="$(sed -n '/"structure_debug": {/,/^  }/p' "$WORK/dump.json")"
grep -q '"running": true' <<<"$section" || fail "structure debug is not running"
grep -q '"ragdoll": false' <<<"$section" || fail "a motor command did not switch the motors back on"
grep -q '"motor_velocity": 1.5' <<<"$section" || fail "three presses of 3 did not give 1.5 rad/s"
angle="$(awk '/"joint_angles_rad"/ { getline; gsub(/[ ,]/, ""); print; exit }' "$WORK/dump.json")"
awk -v a="$angle" 'BEGIN { exit !(a > 0.1 || a < -0.1) }' || fail "the jogged hinge did not turn (angle $angle rad)"
[ -s "$WORK/New_SDK_Physics_environment.cdb" ] || fail "F4 wrote no environment file"
probe "$WORK/debug.png" 260 110 900 530 --not-blank

# F3 loads the saved state as the start state: the hinge starts where F4 left it.
cat >"$WORK/load.txt" <<SCRIPT
click Add box
click Add sphere
click Box1
ctrl+click Sphere1
click Add hinge
frames 1
key f5
key f5
key f3
frames 1
SCRIPT
expect_success --script "$WORK/load.txt" --dump-state "$WORK/load.json"
loaded="$(awk '/"joint_angles_rad"/ { getline; gsub(/[ ,]/, ""); print; exit }' "$WORK/load.json")"
awk -v a="$loaded" 'BEGIN { exit !(a > 0.1 || a < -0.1) }' || fail "F3 did not restore the saved hinge angle (angle $loaded rad)"
echo "ok"
