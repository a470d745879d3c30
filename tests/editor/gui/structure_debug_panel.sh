# Structure debug's panel takes the inspector's place beside the viewport, so the whole
# character stays visible (its raised arm and head too); the driven hinge is highlighted in
# the viewport and the panel; clicking a hinge in the outliner (or 1 / 2) drives it.
source "$(dirname "$0")/lib.sh"
cat >"$WORK/raised.gac.json" <<'JSON'
{
  "format_version": 1,
  "structure": {
    "bodies": [
      {"name": "Torso", "position": [0, 2.5, 0], "half_extents": [0.45, 0.5, 0.25], "colour": [0.3, 0.55, 0.85], "mass": 4},
      {"name": "Head", "shape": "sphere", "radius": 0.25, "position": [0, 3.25, 0], "colour": [0.95, 0.8, 0.65]},
      {"name": "LeftLeg", "position": [0.25, 1.0, 0], "half_extents": [0.15, 1.0, 0.15], "colour": [0.9, 0.55, 0.2]},
      {"name": "RightLeg", "position": [-0.25, 1.0, 0], "half_extents": [0.15, 1.0, 0.15], "colour": [0.35, 0.7, 0.4]},
      {"name": "LeftArm", "position": [0.6, 3.2, 0], "half_extents": [0.1, 0.45, 0.1], "colour": [0.8, 0.35, 0.4]}
    ],
    "hinges": [
      {"name": "LeftHip", "body0": "Torso", "body1": "LeftLeg", "anchor": [0.25, 2.0, 0], "axis": [1, 0, 0],
       "limit_low_deg": -60, "limit_high_deg": 90},
      {"name": "RightHip", "body0": "Torso", "body1": "RightLeg", "anchor": [-0.25, 2.0, 0], "axis": [1, 0, 0],
       "limit_low_deg": -60, "limit_high_deg": 90},
      {"name": "LeftShoulder", "body0": "Torso", "body1": "LeftArm", "anchor": [0.5, 2.85, 0], "axis": [1, 0, 0],
       "limit_low_deg": -180, "limit_high_deg": 180}
    ],
    "fixed_joints": [{"name": "Neck", "body0": "Torso", "body1": "Head"}]
  },
  "task": {"controlled_joints": ["LeftHip", "RightHip", "LeftShoulder"]},
  "view": {"orbit_target": [0, 1.9, 0], "orbit_distance": 6.5, "orbit_yaw_deg": 20, "orbit_pitch_deg": 10}
}
JSON
printf 'frames 2\n' >"$WORK/still.txt"
expect_success "$WORK/raised.gac.json" --script "$WORK/still.txt" --dump-state "$WORK/still.json"
read -r vx0 vx1 <<<"$(jq -r '.layout | "\(.outliner_width | floor) \(1280 - .right_panel_width | floor)"' "$WORK/still.json")"

# Structure debug with the motors on: the character stands; its panel is beside the viewport.
printf 'click Structure debug\nframes 20\n' >"$WORK/debug.txt"
expect_success "$WORK/raised.gac.json" --script "$WORK/debug.txt" --screenshot "$WORK/debug.png" --dump-state "$WORK/debug.json"
expect_json "$WORK/debug.json" '.structure_debug | "\(.running) \(.ragdoll) \(.joint)"' "true false LeftHip"
for label in Ragdoll "Reset simulation" "Stop debug" Faster Slower "Stop motor"; do
  jq -e --arg l "$label" --argjson right "$vx1" '.widgets[$l][0] >= $right' "$WORK/debug.json" >/dev/null ||
    fail "the debug panel's \"$label\" is not beside the viewport: $(jq -c --arg l "$label" '.widgets[$l]' "$WORK/debug.json")"
done
# Nothing of the panel over the character: its head and raised arm show their colours.
read -r hx hy <<<"$(body_screen "$WORK/debug.json" Head)"
read -r ax ay <<<"$(body_screen "$WORK/debug.json" LeftArm)"
[ "$hx" -gt "$vx0" ] && [ "$hx" -lt "$vx1" ] || fail "the head is outside the viewport ($hx)"
probe "$WORK/debug.png" $((hx - 6)) $((hy - 6)) $((hx + 6)) $((hy + 6)) --colour 150 130 110 50 0.5
probe "$WORK/debug.png" $((ax - 4)) $((ay - 10)) $((ax + 4)) $((ay + 10)) --colour 108 47 54 30 0.6
# The driven hinge (LeftHip) is magenta in the viewport; the others are not.
read -r lx ly <<<"$(jq -r '.hinges[0].screen | map(floor) | "\(.[0]) \(.[1])"' "$WORK/debug.json")"
read -r sx sy <<<"$(jq -r '.hinges[2].screen | map(floor) | "\(.[0]) \(.[1])"' "$WORK/debug.json")"
probe "$WORK/debug.png" $((lx - 12)) $((ly - 12)) $((lx + 12)) $((ly + 12)) --colour 240 80 220 30 0.05
probe "$WORK/debug.png" $((sx - 3)) $((sy - 3)) $((sx + 3)) $((sy + 3)) --absent 240 80 220 30

# The outliner chooses the driven hinge; 2 then drives the next one (the selection follows).
printf 'click Structure debug\nframes 5\nclick LeftShoulder\nkey 3\nframes 30\n' >"$WORK/choose.txt"
expect_success "$WORK/raised.gac.json" --script "$WORK/choose.txt" --screenshot "$WORK/choose.png" --dump-state "$WORK/choose.json"
expect_json "$WORK/choose.json" '.structure_debug | "\(.joint) \(.motor_velocity)"' "LeftShoulder 0.5"
expect_json "$WORK/choose.json" '.selected | tostring' '["LeftShoulder"]'
expect_json "$WORK/choose.json" '.structure_debug.joint_angles_rad[2] | fabs > 0.05' true
read -r sx sy <<<"$(jq -r '.hinges[2].screen | map(floor) | "\(.[0]) \(.[1])"' "$WORK/choose.json")"
probe "$WORK/choose.png" $((sx - 15)) $((sy - 15)) $((sx + 15)) $((sy + 15)) --colour 240 80 220 30 0.05
printf 'click Structure debug\nframes 5\nclick LeftShoulder\nkey 2\nframes 2\n' >"$WORK/next.txt"
expect_success "$WORK/raised.gac.json" --script "$WORK/next.txt" --dump-state "$WORK/next.json"
expect_json "$WORK/next.json" '"\(.structure_debug.joint) \(.selected | tostring)"' 'LeftHip ["LeftHip"]'
# Stopping brings the inspector back.
printf 'click Structure debug\nframes 5\nclick Stop debug\nframes 2\n' >"$WORK/stop.txt"
expect_success "$WORK/raised.gac.json" --script "$WORK/stop.txt" --dump-state "$WORK/stop.json"
expect_json "$WORK/stop.json" '.structure_debug.running' false
expect_json "$WORK/stop.json" '.widgets | has("Problems box")' true
echo "ok"
