# The smaller things a new user trips over: Mirror knows "LegL", the Help window lists every
# key without cutting any row off, the outliner counts the poses it lists, the timeline says
# "1 key-pose" and is not cut off, and the fields carry their units.
source "$(dirname "$0")/lib.sh"
type_into() {  # type_into LABEL VALUE: the script lines that type VALUE into a field
  printf 'ctrl+click %s\nkey ctrl+a\ntype %s\nkey enter\n' "$1" "$2"
}

# A box named LegL at x = 1, mirrored: LegR at x = -1.
{ echo "click Add box"; printf 'click Name\nkey ctrl+a\ntype LegL\nkey enter\n'; type_into "Position (m) x" 1
  printf 'click Mirror\nframes 2\n'; } >"$WORK/mirror.txt"
expect_success --script "$WORK/mirror.txt" --screenshot "$WORK/mirror.png" --dump-state "$WORK/mirror.json"
expect_json "$WORK/mirror.json" '[.bodies[].name] | tostring' '["LegL","LegR"]'
expect_json "$WORK/mirror.json" '.bodies[1].position | tostring' '[-1,0.5,0]'
expect_json "$WORK/mirror.json" '.selected | tostring' '["LegR"]'
expect_json "$WORK/mirror.json" '.bodies[1].orientation_axis | tostring' '[0,1,0]'
expect_json "$WORK/mirror.json" '.status_message' 'Mirrored 1 body through x = 0'
# The units are on the fields.
for label in "Position (m) x" "Half-extents (m) y" "Mass (kg)" "COM offset (m) z" "Angle (deg)"; do
  jq -e --arg l "$label" '.widgets | has($l)' "$WORK/mirror.json" >/dev/null || fail "no field \"$label\""
done

# Help > Keyboard shortcuts and about: the window lies inside the editor's window.
printf 'click Help\nclick Keyboard shortcuts and about\nframes 3\n' >"$WORK/help.txt"
expect_success --script "$WORK/help.txt" --screenshot "$WORK/help.png" --dump-state "$WORK/help.json"
expect_json "$WORK/help.json" '.widgets["About GAC Editor"] | .[0] >= 0 and .[1] >= 0 and .[2] <= 1280 and .[3] <= 720' true
read -r wx0 wy0 wx1 wy1 <<<"$(jq -r '.widgets["About GAC Editor"] | map(floor) | join(" ")' "$WORK/help.json")"
[ $((wy1 - wy0)) -gt 300 ] || fail "the help window is only $((wy1 - wy0)) pixels tall"
probe "$WORK/help.png" "$wx0" "$wy0" "$wx1" "$wy1" --not-blank

# One key-pose (with the time cursor at 0 s, where none may be: halfway to the end): the
# outliner lists three poses and says so; the timeline says "1 key-pose", uncut.
printf 'click Add key-pose\nframes 2\n' >"$WORK/pose.txt"
expect_success --script "$WORK/pose.txt" --screenshot "$WORK/pose.png" --dump-state "$WORK/pose.json"
expect_json "$WORK/pose.json" '.key_poses[0].time' 2.5
expect_json "$WORK/pose.json" '[.problems[] | select(contains("warning: ") | not)] | length' 0
expect_json "$WORK/pose.json" '.widgets | has("Poses (3)")' true
summary="$(jq -r '.widgets | keys[] | select(startswith("1 key-pose"))' "$WORK/pose.json")"
case "$summary" in "1 key-pose, animation 5.00 s" | "1 key-pose, 5.00 s") ;; *) fail "the timeline says '$summary'" ;; esac
# It ends inside the timeline (left of the inspector).
expect_json "$WORK/pose.json" ".widgets[\"$summary\"][2] <= 1280 - .layout.right_panel_width" true
echo "ok"
