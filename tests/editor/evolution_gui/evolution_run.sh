# Builds a two-body character with a hinge, drags its final pose, sets a tiny population in
# the Settings tab, starts the evolution, waits for generation 2, pauses and waits until the
# pause took effect (the generation in progress finishes first, which takes longer than any
# fixed number of frames on a slow build) and until the viewport plays (a new best is
# simulated for the viewport before it plays): the dump follows the runner, the plots have
# points, the viewport plays the animation.
source "$(dirname "$0")/evolution_lib.sh"
final_pose_scene "$WORK/built.json"
{ cat "$WORK/build.txt"; cat <<SCRIPT
drag $sx $sy $((sx + 100)) $((sy - 40))
frames 2
click Evolution
click Settings
ctrl+click Individuals
key ctrl+a
type 8
key enter
frames 2
click Run
click Start evolution
click_at 1050 78
wait_until generation 2 timeout 60
click Pause
wait_until paused timeout 60
wait_until playing timeout 60
frames 45
screenshot $WORK/later.png
click Play
ctrl+click Time
key ctrl+a
type 0
key enter
frames 2
screenshot $WORK/start.png
ctrl+click Time
key ctrl+a
type 5
key enter
frames 2
screenshot $WORK/end.png
SCRIPT
} >"$WORK/evolve.txt"
expect_success --script "$WORK/evolve.txt" --dump-state "$WORK/dump.json"
expect_json "$WORK/dump.json" .position_goal_count 1
expect_true "$WORK/dump.json" '.generation >= 2'
expect_true "$WORK/dump.json" '(.best_fitness | type) == "number"'
expect_true "$WORK/dump.json" '.evolution_running and .evolution_state == "paused"'
# The Settings tab's edit reached the document and the run.
expect_true "$WORK/dump.json" '.settings_population == 8 and .population_size == 8'
expect_true "$WORK/dump.json" '(.best_genome | length) == 3 and .shown_genome == .best_genome'
expect_true "$WORK/dump.json" '(.best_fitness_history | length) == .generation'
# The viewport plays the best individual's 5-s animation: both bodies have a place in it.
expect_true "$WORK/dump.json" '(.shown_bodies | length) == 2 and .playback_duration > 4.9'
# The plots have points: the best fitness line is green, the mean line blue.
probe "$WORK/later.png" 840 512 1258 576 --colour 102 209 128 40 0.002
probe "$WORK/later.png" 840 582 1258 645 --colour 92 153 242 40 0.002
# It played on (the clock moved) until Play was unchecked, and the animation moves: at its end
# the viewport shows the bodies elsewhere than at its start. (Over a fixed number of frames
# a best may happen to stand still: which generation it pauses at depends on the timing.)
expect_true "$WORK/dump.json" '.playback_time == 5'
changed="$(differing_pixels "$WORK/start.png" "$WORK/end.png" 250 100 830 540)"
[ "$changed" -gt 200 ] || fail "the viewport shows the same at the animation's start and end ($changed pixels)"
echo "ok"
