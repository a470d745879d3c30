# The Run tab's plots (issue 13), drawn by the editor's one plot widget: axes with tick labels,
# the values under the mouse, a zoom into a range of generations by dragging across it, a log
# scale, and every gene over the generations with the chosen one highlighted.
source "$(dirname "$0")/evolution_lib.sh"
tiny_sample "$WORK/tiny.gac.json"
run_lines() {
  cat <<SCRIPT
click Evolution
click Start evolution
click_at 1050 78
wait_until generation 12 timeout 120
click Pause
wait_until paused timeout 60
move 1050 400
wheel -40
frames 30
SCRIPT
}
# rect DUMP LABEL: "X0 Y0 X1 Y1" of a recorded widget, whole pixels.
rect() { jq -r --arg l "$2" '.widgets[$l] | map(floor) | join(" ")' "$1"; }
# ticks DUMP PLOT AXIS: the tick labels drawn on that axis, one per line.
ticks() { jq -r --arg p "$2 $3 tick " '.widgets | keys[] | select(startswith($p)) | ltrimstr($p)' "$1"; }

{ run_lines; echo "screenshot $WORK/plain.png"; } >"$WORK/plain.txt"
expect_success "$WORK/tiny.gac.json" --script "$WORK/plain.txt" --dump-state "$WORK/plain.json"
read -r px0 py0 px1 py1 <<<"$(rect "$WORK/plain.json" "Fitness plot")"
[ -n "$px0" ] && [ "$py1" -lt 720 ] || fail "the fitness plot is not in the window: $(rect "$WORK/plain.json" "Fitness plot")"
# Axes: a generation axis from 1 to the latest generation with several labelled ticks, and a
# fitness axis with labelled ticks; the labels are drawn (text pixels where the dump says).
x_ticks="$(ticks "$WORK/plain.json" "Fitness plot" x | sort -n)"
[ "$(echo "$x_ticks" | wc -l)" -ge 3 ] || fail "fewer than 3 generation ticks: $x_ticks"
# Pause lets the generation in progress finish, so the plot ends at 12 or a little later.
latest="$(jq -r .generation "$WORK/plain.json")"
[ "$latest" -ge 12 ] || fail "paused at generation $latest, before 12"
awk -v lo="$(echo "$x_ticks" | head -1)" -v hi="$(echo "$x_ticks" | tail -1)" -v latest="$latest" \
  'BEGIN { exit !(lo >= 1 && lo <= 3 && hi >= latest - 3 && hi <= latest) }' ||
  fail "the generation ticks do not span generations 1 to $latest: $x_ticks"
[ "$(ticks "$WORK/plain.json" "Fitness plot" y | wc -l)" -ge 2 ] || fail "fewer than 2 fitness ticks"
for label in $(echo "$x_ticks" | head -2); do
  read -r tx0 ty0 tx1 ty1 <<<"$(rect "$WORK/plain.json" "Fitness plot x tick $label")"
  probe "$WORK/plain.png" "$tx0" "$ty0" "$((tx1 + 1))" "$((ty1 + 1))" --colour 190 190 200 60 0.05
done
# Both lines are drawn: green best, blue mean.
probe "$WORK/plain.png" "$px0" "$py0" "$px1" "$py1" --colour 102 209 128 40 0.002
probe "$WORK/plain.png" "$px0" "$py0" "$px1" "$py1" --colour 92 153 242 40 0.002
# The gene plot highlights one gene in yellow.
read -r gx0 gy0 gx1 gy1 <<<"$(rect "$WORK/plain.json" "Genes plot")"
if [ -n "$gx0" ] && [ "$gy1" -lt 720 ]; then
  probe "$WORK/plain.png" "$gx0" "$gy0" "$gx1" "$gy1" --colour 255 220 90 40 0.002
fi

# The value under the mouse: hovering the plot's middle shows a readout beside the pointer.
mx=$(((px0 + px1) / 2)) my=$(((py0 + py1) / 2))
{ run_lines; echo "screenshot $WORK/before_hover.png"; echo "move $mx $my"; echo "frames 3";
  echo "screenshot $WORK/hover.png"; } >"$WORK/hover.txt"
expect_success "$WORK/tiny.gac.json" --script "$WORK/hover.txt" --dump-state "$WORK/hover.json"
changed="$(differing_pixels "$WORK/before_hover.png" "$WORK/hover.png" "$mx" "$((my - 10))" "$((mx + 200))" "$((my + 120))")"
[ "$changed" -gt 300 ] || fail "no readout appeared beside the pointer ($changed pixels changed)"

# Zoom: dragging across the middle fifth of the plot shows only those generations.
zx0=$((px0 + (px1 - px0) * 2 / 5)) zx1=$((px0 + (px1 - px0) * 3 / 5))
{ run_lines; echo "drag $zx0 $my $zx1 $my"; echo "frames 3"; echo "move 20 700"; echo "frames 2";
  echo "screenshot $WORK/zoomed.png"; } >"$WORK/zoom.txt"
expect_success "$WORK/tiny.gac.json" --script "$WORK/zoom.txt" --dump-state "$WORK/zoomed.json"
zoomed="$(ticks "$WORK/zoomed.json" "Fitness plot" x | sort -n)"
[ -n "$zoomed" ] || fail "no generation ticks after the zoom"
awk -v lo="$(echo "$zoomed" | head -1)" -v hi="$(echo "$zoomed" | tail -1)" 'BEGIN { exit !(lo >= 3 && hi <= 10) }' ||
  fail "after zooming into the middle the ticks still span $(echo $zoomed)"
[ "$(echo "$zoomed" | wc -l)" -lt "$(echo "$x_ticks" | wc -l)" ] || [ "$(echo "$zoomed" | head -1)" -gt "$(echo "$x_ticks" | head -1)" ] ||
  fail "the zoom did not narrow the generations shown"

# Log scale over all generations: the fitness ticks are 1, 2 or 5 times powers of ten.
{ run_lines; echo "click Fitness plot log scale"; echo "frames 3"; echo "move 20 700"; echo "frames 2";
  echo "screenshot $WORK/log.png"; } >"$WORK/log.txt"
expect_success "$WORK/tiny.gac.json" --script "$WORK/log.txt" --dump-state "$WORK/log.json"
y_log="$(ticks "$WORK/log.json" "Fitness plot" y)"
[ -n "$y_log" ] || fail "no fitness ticks on the log scale"
for tick in $y_log; do
  awk -v t="$tick" 'BEGIN { f = log(t) / log(10) + 1e-9; e = int(f); if (e > f) e--; m = t / 10 ^ e
                             exit !(m > 0.999 && m < 1.001 || m > 1.999 && m < 2.001 || m > 4.999 && m < 5.001) }' ||
    fail "log-scale tick $tick is not 1, 2 or 5 times a power of ten (ticks: $(echo $y_log))"
done
[ "$(ticks "$WORK/log.json" "Fitness plot" y | sort)" != "$(ticks "$WORK/plain.json" "Fitness plot" y | sort)" ] ||
  fail "the log scale left the fitness ticks as they were"
echo "ok"
