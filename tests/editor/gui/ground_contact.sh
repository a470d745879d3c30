# A box resized on the ground stays on it (inspector field and R gizmo); resized about its
# centre it sinks, and the editor (the body's mark, the outliner, the status bar) and
# `gac validate` (FILE:LINE) report it; new bodies land on the ground beside the others;
# a body started inside another it is not joined to is reported too.
source "$(dirname "$0")/lib.sh"
GAC="$6"
resize_y='ctrl+click Half-extents (m) y
key ctrl+a
type 1.3
key enter'

# Half-extents y 1.3 typed into the inspector: the bottom stays on the ground.
printf 'click Add box\n%s\nframes 2\n' "$resize_y" >"$WORK/field.txt"
expect_success --script "$WORK/field.txt" --screenshot "$WORK/field.png" --dump-state "$WORK/field.json"
[ "$(body_field "$WORK/field.json" Box1 half_extents)" = "[0.5,1.3,0.5]" ] || fail "the half-extents are not (0.5, 1.3, 0.5)"
[ "$(body_field "$WORK/field.json" Box1 position)" = "[0,1.3,0]" ] || fail "the resized box did not keep its bottom on the ground"
expect_json "$WORK/field.json" .problem_count 0
# The status bar says Valid (green), with no warning colour.
probe "$WORK/field.png" 0 694 60 718 --colour 115 217 128 60 0.02
probe "$WORK/field.png" 0 694 600 718 --absent 242 204 89 12

# The R gizmo's y handle dragged up: taller, still standing on the ground.
printf 'click Add box\nkey r\nframes 2\n' >"$WORK/gizmo_find.txt"
expect_success --script "$WORK/gizmo_find.txt" --dump-state "$WORK/gizmo_find.json"
expect_json "$WORK/gizmo_find.json" .gizmo.mode resize
read -r hx hy <<<"$(jq -r '.gizmo.handles[1] | "\(.[0] | floor) \(.[1] | floor)"' "$WORK/gizmo_find.json")"
printf 'click Add box\nkey r\nframes 2\ndrag %d %d %d %d\nframes 2\n' "$hx" "$((hy + 1))" "$hx" "$((hy - 60))" >"$WORK/gizmo.txt"
expect_success --script "$WORK/gizmo.txt" --screenshot "$WORK/gizmo.png" --dump-state "$WORK/gizmo.json"
jq -e '.bodies[0] | .half_extents[1] > 0.9 and ((.position[1] - .half_extents[1]) | fabs) < 1e-9' "$WORK/gizmo.json" >/dev/null ||
  fail "the gizmo resize did not keep the box on the ground: $(jq -c '.bodies[0] | [.position, .half_extents]' "$WORK/gizmo.json")"
expect_json "$WORK/gizmo.json" .problem_count 0

# About the centre: the box reaches 0.8 into the ground. A sphere added next lands on the
# ground beside it, clear of it. The document is saved for gac validate.
printf 'click Add box\nclick Resize about the centre\n%s\nclick Add sphere\nclick Box1\nframes 2\nsave %s\n' \
  "$resize_y" "$WORK/sunk.gac.json" >"$WORK/centre.txt"
expect_success --script "$WORK/centre.txt" --screenshot "$WORK/centre.png" --dump-state "$WORK/centre.json"
[ "$(body_field "$WORK/centre.json" Box1 position)" = "[0,0.5,0]" ] || fail "resizing about the centre moved the box"
[ "$(body_field "$WORK/centre.json" Sphere1 position)" = "[1.2,0.5,0]" ] || fail "the sphere is not on the ground beside the box"
expect_json "$WORK/centre.json" .problem_count 1
jq -e '.problems[0] | startswith("/structure/bodies/0/position: warning: body \"Box1\" starts 0.8 inside the ground")' \
  "$WORK/centre.json" >/dev/null || fail "no warning about the box in the ground: $(jq -c .problems "$WORK/centre.json")"
# On the body: the red mark over the box and its red footprint on the ground.
read -r bx by <<<"$(body_screen "$WORK/centre.json" Box1)"
probe "$WORK/centre.png" $((bx - 40)) $((by - 160)) $((bx + 40)) $((by - 20)) --colour 235 60 50 20 0.01
probe "$WORK/centre.png" $((bx - 80)) $((by - 20)) $((bx + 80)) $((by + 60)) --colour 235 60 50 20 0.002
# In the status bar: the warning, in its colour, instead of "Valid".
probe "$WORK/centre.png" 0 694 500 718 --colour 242 204 89 60 0.02
probe "$WORK/centre.png" 0 694 60 718 --absent 115 217 128 20
# In the inspector: the position field it concerns in the warning colour, the warning in the Problems box.
read -r zx0 zy0 zx1 zy1 <<<"$(jq -r '.widgets["Position (m) z"] | map(floor) | join(" ")' "$WORK/centre.json")"
probe "$WORK/centre.png" "$zx1" "$zy0" 1270 "$zy1" --colour 242 204 89 40 0.01
read -r px0 py0 px1 py1 <<<"$(jq -r '.widgets["Problems box"] | map(floor) | join(" ")' "$WORK/centre.json")"
probe "$WORK/centre.png" "$px0" "$py0" "$px1" "$py1" --colour 242 204 89 40 0.003
# In the outliner: the (!) after Box1, in the warning colour.
probe "$WORK/centre.png" 60 126 100 144 --colour 242 204 89 40 0.02

# gac validate reports it at the line of the box's position, as a warning.
"$GAC" validate "$WORK/sunk.gac.json" >"$WORK/validate.txt" || fail "gac validate failed on a project with a warning"
line="$(grep -n '"position"' "$WORK/sunk.gac.json" | head -1 | cut -d: -f1)"
grep -qF "$WORK/sunk.gac.json:$line: /structure/bodies/0/position: warning: body \"Box1\" starts 0.8 inside the ground" \
  "$WORK/validate.txt" || fail "gac validate does not report the box at line $line: $(cat "$WORK/validate.txt")"
grep -qF "valid (2 bodies, 0 joints, genome length 0, 1 warning)" "$WORK/validate.txt" || fail "wrong verdict: $(cat "$WORK/validate.txt")"

# A project written by hand: a ball that starts inside a box it is not joined to.
cat >"$WORK/ball.gac.json" <<'JSON'
{
  "format_version": 1,
  "structure": {
    "bodies": [
      {"name": "Crate", "position": [0, 0.5, 0], "colour": [0.3, 0.55, 0.85]},
      {"name": "Ball", "shape": "sphere", "radius": 0.4, "position": [0.6, 0.5, 0], "colour": [0.9, 0.55, 0.2]}
    ]
  }
}
JSON
printf 'frames 3\n' >"$WORK/ball.txt"
expect_success "$WORK/ball.gac.json" --script "$WORK/ball.txt" --screenshot "$WORK/ball.png" --dump-state "$WORK/ball.json"
jq -e '.problems == ["/structure/bodies/1/position: warning: body \"Ball\" starts 0.3 inside body \"Crate\", which no joint connects it to: the physics will push them apart; move one of them"]' \
  "$WORK/ball.json" >/dev/null || fail "the overlap is not reported: $(jq -c .problems "$WORK/ball.json")"
read -r sx sy <<<"$(body_screen "$WORK/ball.json" Ball)"
probe "$WORK/ball.png" $((sx - 40)) $((sy - 120)) $((sx + 40)) $((sy - 10)) --colour 235 60 50 20 0.01
probe "$WORK/ball.png" 0 694 500 718 --colour 242 204 89 60 0.02
echo "ok"
