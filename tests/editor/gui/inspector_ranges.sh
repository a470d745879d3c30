# The inspector refuses values that can never work (sizes and masses must be positive),
# shows problems in a box of fixed height that never moves a field, and Start evolution on
# an unsaved invalid document names what is wrong (no file, line or model path).
source "$(dirname "$0")/lib.sh"
type_into() {  # type_into LABEL VALUE: the script lines that type VALUE into a field
  printf 'ctrl+click %s\nkey ctrl+a\ntype %s\nkey enter\n' "$1" "$2"
}

# Half-extents -1, mass 0, radius -2: each is held at the smallest value that works.
{ echo "click Add box"; type_into "Half-extents (m) x" -1; type_into "Mass (kg)" 0
  echo "click Add sphere"; type_into "Radius (m)" -2; echo "frames 2"; } >"$WORK/ranges.txt"
expect_success --script "$WORK/ranges.txt" --screenshot "$WORK/ranges.png" --dump-state "$WORK/ranges.json"
expect_json "$WORK/ranges.json" '.bodies[0].half_extents | tostring' "[0.001,0.5,0.5]"
expect_json "$WORK/ranges.json" '.bodies[0].mass' 0.001
expect_json "$WORK/ranges.json" '.bodies[1].radius' 0.001
expect_json "$WORK/ranges.json" '.problem_count' 0

# A hinge with its low limit above the high one: a problem. Every inspector field stays
# where it was, the problem appears in the box (red text), the fields concerned turn red.
build="$(two_body_hinge_lines; echo "frames 2")"
printf '%s\n' "$build" >"$WORK/valid.txt"
expect_success --script "$WORK/valid.txt" --screenshot "$WORK/valid.png" --dump-state "$WORK/valid.json"
{ echo "$build"; type_into "Low limit (deg)" 120; echo "frames 2"; } >"$WORK/invalid.txt"
expect_success --script "$WORK/invalid.txt" --screenshot "$WORK/invalid.png" --dump-state "$WORK/invalid.json"
expect_json "$WORK/invalid.json" '.problems | tostring' \
  '["/structure/hinges/0/limit_low_deg: joint \"Hinge1\": low limit 120 is above high limit 90"]'
inspector_rects() { jq -S '.widgets | with_entries(select(.value[0] >= 910))' "$1"; }
[ "$(inspector_rects "$WORK/valid.json" | jq length)" -ge 10 ] || fail "too few inspector widgets recorded"
diff <(inspector_rects "$WORK/valid.json") <(inspector_rects "$WORK/invalid.json") ||
  fail "an inspector widget moved when the problem appeared"
read -r px0 py0 px1 py1 <<<"$(jq -r '.widgets["Problems box"] | map(floor) | join(" ")' "$WORK/invalid.json")"
probe "$WORK/invalid.png" "$px0" "$py0" "$px1" "$py1" --colour 242 107 97 40 0.003
probe "$WORK/valid.png" "$px0" "$py0" "$px1" "$py1" --absent 242 107 97 40
# The low limit field is drawn in red (its label, right of the field).
read -r lx0 ly0 lx1 ly1 <<<"$(jq -r '.widgets["Low limit (deg)"] | map(floor) | join(" ")' "$WORK/invalid.json")"
probe "$WORK/invalid.png" "$lx0" "$ly0" 1280 "$ly1" --colour 242 107 97 40 0.02
probe "$WORK/valid.png" "$lx0" "$ly0" 1280 "$ly1" --absent 242 107 97 40

# Start evolution on that unsaved document: refused, naming the joint, with no file line.
{ cat "$WORK/invalid.txt"; printf 'click Evolution\nclick Start evolution\nframes 3\n'; } >"$WORK/start.txt"
expect_success --script "$WORK/start.txt" --screenshot "$WORK/start.png" --dump-state "$WORK/start.json"
expect_json "$WORK/start.json" '.evolution_running' false
expect_json "$WORK/start.json" '.evolution_error | contains("joint \"Hinge1\": low limit 120 is above high limit 90")' true
expect_json "$WORK/start.json" '.evolution_error | test(":[0-9]+:|/structure|<input>")' false
expect_json "$WORK/start.json" '.status_message | startswith("Cannot start the evolution: the document has 1 problem: joint \"Hinge1\"")' true
echo "ok"
