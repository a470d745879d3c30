# The shown animation kept in the document: Use shown individual stores its genome, Save
# writes it in the .gac.json, Export animation... writes its trajectory (which `gac
# simulate --genome` of the kept genome reproduces), and reopening the document plays it.
source "$(dirname "$0")/results_lib.sh"
tiny_sample "$WORK/tiny.gac.json"
RUNS="$WORK/runs"
{ start_run_lines "$RUNS"; kept_animation_lines "$WORK/kept.gac.json"; cat <<SCRIPT
type $WORK/animation.json
frames 1
click Export
frames 2
screenshot $WORK/kept.png
SCRIPT
} >"$WORK/keep.txt"
expect_success "$WORK/tiny.gac.json" --script "$WORK/keep.txt" --dump-state "$WORK/kept_dump.json"
expect_true "$WORK/kept_dump.json" '(.animation_genome | length) == 3 and .animation_genome == .shown_genome'
expect_true "$WORK/kept_dump.json" '.dirty == false'
same_numbers "$WORK/kept.gac.json" .evolution.animation_genome "$WORK/kept_dump.json" .shown_genome ||
  fail "the saved document does not keep the shown genome"
# The exported trajectory is what `gac simulate --genome` of the kept genome writes, bit for bit.
[ -s "$WORK/animation.json" ] || fail "Export animation... wrote nothing"
jq '{genome: .evolution.animation_genome}' "$WORK/kept.gac.json" >"$WORK/kept.genome.json"
expect_gac simulate "$WORK/kept.gac.json" --genome "$WORK/kept.genome.json" --trajectory "$WORK/simulated.json"
cmp -s "$WORK/animation.json" "$WORK/simulated.json" || fail "the exported animation differs from gac simulate's"
[ "$(jq '.frames | length' "$WORK/animation.json")" -gt 100 ] || fail "the exported animation has too few frames"

# Reopened, the document plays its kept animation.
# It waits until the animation plays: a count of frames can run out before its simulation does.
printf 'wait_until playing timeout 60\nframes 5\nscreenshot %s\n' "$WORK/reopened.png" >"$WORK/reopen.txt"
expect_success "$WORK/kept.gac.json" --script "$WORK/reopen.txt" --dump-state "$WORK/reopened.json"
expect_true "$WORK/reopened.json" '.shown_individual == "loaded" and .shown_genome == .animation_genome'
expect_true "$WORK/reopened.json" '.playback_duration > 4.9 and .playback_time > 0 and (.shown_bodies | length) == 2'
expect_true "$WORK/reopened.json" '.evolution_state == "not_started"'

echo "ok"
