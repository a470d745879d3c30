# Add hinge between the issue's torso and leg (the leg's top face against the torso's
# bottom): the anchor is the centre of the face they share, the axis pitch (X); the new
# hinge is selected, its axis shown in the inspector and changed there with one click.
source "$(dirname "$0")/lib.sh"
cat >"$WORK/biped.gac.json" <<'JSON'
{
  "format_version": 1,
  "structure": {
    "bodies": [
      {"name": "Torso", "position": [0, 2.3, 0], "half_extents": [0.5, 0.3, 0.3], "colour": [0.3, 0.55, 0.85]},
      {"name": "Leg", "position": [-0.3, 1.1, 0], "half_extents": [0.15, 0.9, 0.15], "colour": [0.9, 0.55, 0.2]},
      {"name": "Ball", "shape": "sphere", "radius": 0.3, "position": [2, 0.3, 0], "colour": [0.35, 0.7, 0.4]}
    ]
  },
  "view": {"orbit_target": [0, 1.3, 0], "orbit_distance": 7}
}
JSON
add='click Torso
ctrl+click Leg
click Add hinge
frames 2'
printf '%s\n' "$add" >"$WORK/add.txt"
expect_success "$WORK/biped.gac.json" --script "$WORK/add.txt" --screenshot "$WORK/added.png" --dump-state "$WORK/added.json"
expect_json "$WORK/added.json" '.hinges[0] | [.body0, .body1] | join(" ")' "Torso Leg"
expect_json "$WORK/added.json" '.hinges[0].anchor | map(. * 1000 | round) | tostring' "[-300,2000,0]"
expect_json "$WORK/added.json" '.hinges[0].axis | tostring' "[1,0,0]"
expect_json "$WORK/added.json" '.selected_kind' hinge
expect_json "$WORK/added.json" '.problem_count' 0
# The inspector shows it at once: "Pitch (X)" is the chosen one of the three axis buttons.
probe "$WORK/added.png" 1000 148 1100 170 --colour 66 130 215 8 0.02
probe "$WORK/added.png" 1180 148 1280 170 --absent 66 130 215 8

# One click makes it roll (Z), one undo step.
printf '%s\nclick Roll (Z)\nframes 2\n' "$add" >"$WORK/roll.txt"
expect_success "$WORK/biped.gac.json" --script "$WORK/roll.txt" --screenshot "$WORK/roll.png" --dump-state "$WORK/roll.json"
expect_json "$WORK/roll.json" '.hinges[0].axis | tostring' "[0,0,1]"
expect_json "$WORK/roll.json" '.undo_count' 2
probe "$WORK/roll.png" 1180 148 1280 170 --colour 66 130 215 8 0.02
probe "$WORK/roll.png" 1000 148 1100 170 --absent 66 130 215 8

# Bodies apart (the leg and the ball on the ground): midway between their nearest points.
printf 'click Leg\nctrl+click Ball\nclick Add hinge\nframes 2\n' >"$WORK/apart.txt"
expect_success "$WORK/biped.gac.json" --script "$WORK/apart.txt" --dump-state "$WORK/apart.json"
# The leg's nearest point to the ball's centre (2, 0.3, 0) is (-0.15, 0.3, 0); the ball's is (1.7, 0.3, 0).
expect_json "$WORK/apart.json" '.hinges[0].anchor | map(. * 1000 | round) | tostring' "[775,300,0]"
echo "ok"
