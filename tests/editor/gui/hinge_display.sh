# Hinges can be told apart: the selected one is magenta with an arrowhead on its positive
# end and its limit arc, the others stay yellow; the hinge or body under the pointer is
# named; an arrow on the ground shows which way the character faces (+Z).
source "$(dirname "$0")/lib.sh"
cat >"$WORK/biped.gac.json" <<'JSON'
{
  "format_version": 1,
  "structure": {
    "bodies": [
      {"name": "Torso", "position": [0, 2.3, 0], "half_extents": [0.5, 0.3, 0.3], "colour": [0.3, 0.55, 0.85]},
      {"name": "LeftLeg", "position": [0.3, 1.0, 0], "half_extents": [0.15, 1.0, 0.15], "colour": [0.9, 0.55, 0.2]},
      {"name": "RightLeg", "position": [-0.3, 1.0, 0], "half_extents": [0.15, 1.0, 0.15], "colour": [0.35, 0.7, 0.4]}
    ],
    "hinges": [
      {"name": "LeftHip", "body0": "Torso", "body1": "LeftLeg", "anchor": [0.3, 2.0, 0], "axis": [1, 0, 0],
       "limit_low_deg": -60, "limit_high_deg": 90},
      {"name": "RightHip", "body0": "Torso", "body1": "RightLeg", "anchor": [-0.3, 2.0, 0], "axis": [1, 0, 0],
       "limit_low_deg": -60, "limit_high_deg": 90}
    ]
  },
  "task": {"controlled_joints": ["LeftHip", "RightHip"]},
  "view": {"orbit_target": [0, 1.3, 0], "orbit_distance": 4.5, "orbit_yaw_deg": 20, "orbit_pitch_deg": 15}
}
JSON
magenta="240 80 220"
yellow="250 205 70"
# around X Y R: the square of half-size R around a point, for png_probe.
around() { printf '%d %d %d %d' "$(($1 - $3))" "$(($2 - $3))" "$(($1 + $3))" "$(($2 + $3))"; }
point() { jq -r "$2 | map(floor) | \"\\(.[0]) \\(.[1])\"" "$1"; }

# Nothing selected: every hinge is yellow, nothing magenta.
printf 'frames 2\n' >"$WORK/none.txt"
expect_success "$WORK/biped.gac.json" --script "$WORK/none.txt" --screenshot "$WORK/none.png" --dump-state "$WORK/none.json"
probe "$WORK/none.png" 250 68 910 544 --absent $magenta 30
read -r lx ly <<<"$(point "$WORK/none.json" '.hinges[0].screen')"
probe "$WORK/none.png" $(around "$lx" "$ly" 4) --colour $yellow 40 0.2

# LeftHip selected (in the outliner): magenta at its anchor, at its positive end (the
# arrowhead) and over its limit arc; RightHip's anchor stays yellow.
printf 'click LeftHip\nframes 2\n' >"$WORK/selected.txt"
expect_success "$WORK/biped.gac.json" --script "$WORK/selected.txt" --screenshot "$WORK/selected.png" --dump-state "$WORK/selected.json"
expect_json "$WORK/selected.json" '.selected | tostring' '["LeftHip"]'
read -r lx ly <<<"$(point "$WORK/selected.json" '.hinges[0].screen')"
read -r px py <<<"$(point "$WORK/selected.json" '.hinges[0].positive_screen')"
read -r rx ry <<<"$(point "$WORK/selected.json" '.hinges[1].screen')"
probe "$WORK/selected.png" $(around "$lx" "$ly" 4) --colour $magenta 30 0.3
probe "$WORK/selected.png" $(around "$px" "$py" 8) --colour $magenta 30 0.1
probe "$WORK/selected.png" $(around "$rx" "$ry" 3) --colour $yellow 40 0.2
probe "$WORK/selected.png" $(around "$rx" "$ry" 3) --absent $magenta 30
# The limit arc lies below the anchor, towards the leg (the arc's translucent fill and edge).
probe "$WORK/selected.png" $((lx - 40)) "$ly" $((lx + 40)) $((ly + 45)) --colour 240 80 220 60 0.05

# The character faces +Z: the arrow on the ground in front of it.
read -r fx fy <<<"$(point "$WORK/selected.json" '.facing_arrow.to')"
[ "$fx" -gt 250 ] && [ "$fx" -lt 910 ] || fail "no facing arrow in the viewport ($fx $fy)"
probe "$WORK/selected.png" $(around "$fx" "$fy" 8) --colour 120 200 255 30 0.1

# The pointer on RightHip's anchor names it (a tooltip); on the torso it names the body.
printf 'click LeftHip\nmove %d %d\nframes 2\n' "$rx" "$ry" >"$WORK/hover.txt"
expect_success "$WORK/biped.gac.json" --script "$WORK/hover.txt" --screenshot "$WORK/hover.png" --dump-state "$WORK/hover.json"
expect_json "$WORK/hover.json" '.viewport_hover | "\(.kind) \(.name)"' "hinge RightHip"
expect_json "$WORK/hover.json" '.selected | tostring' '["LeftHip"]'
# The tooltip's window is drawn beside the pointer.
probe "$WORK/hover.png" $((rx + 20)) $((ry + 15)) $((rx + 200)) $((ry + 45)) --not-blank
read -r tx ty <<<"$(point "$WORK/hover.json" '.bodies[0].screen')"
printf 'move %d %d\nframes 2\n' "$tx" "$((ty - 25))" >"$WORK/body.txt"
expect_success "$WORK/biped.gac.json" --script "$WORK/body.txt" --screenshot "$WORK/body.png" --dump-state "$WORK/body.json"
expect_json "$WORK/body.json" '.viewport_hover | "\(.kind) \(.name)"' "body Torso"
echo "ok"
