# Pause holds the run between generations, Resume continues it, Stop ends it; waiting for a
# generation that never comes fails the script with exit code 3.
source "$(dirname "$0")/evolution_lib.sh"
tiny_sample "$WORK/tiny.gac.json"
start="click Evolution
click Start evolution
click_at 1050 78
wait_until generation 1 timeout 60"

# Paused: the generation stays put, and a wait for a later one times out.
printf '%s\nclick Pause\nwait_until paused timeout 60\nwait_until generation 1000 timeout 3\n' "$start" >"$WORK/pause.txt"
run_editor "$WORK/tiny.gac.json" --script "$WORK/pause.txt" --dump-state "$WORK/paused.json"
# xvfb-run itself exits 5 (hiding the editor's code) when it cannot clean up after Xvfb.
[ "$EXIT_CODE" -eq 3 ] || { [ "$EXIT_CODE" -eq 5 ] && grep -q "xvfb-run: error: problem while cleaning up" "$WORK/stderr.txt"; } ||
  fail "waiting while paused gave exit code $EXIT_CODE, expected 3"
grep -q "pause.txt:7: wait_until generation 1000: timed out after 3 s" "$WORK/stderr.txt" || fail "the timeout does not say so"
expect_true "$WORK/paused.json" '.evolution_state == "paused" and .evolution_running'
paused_at="$(json_value "$WORK/paused.json" .generation)"
expect_true "$WORK/paused.json" "(.best_fitness_history | length) == $paused_at"

# Resumed: later generations come.
printf '%s\nclick Pause\nwait_until paused timeout 60\nclick Resume\nwait_until generation 4 timeout 60\n' "$start" >"$WORK/resume.txt"
expect_success "$WORK/tiny.gac.json" --script "$WORK/resume.txt" --dump-state "$WORK/resumed.json"
expect_true "$WORK/resumed.json" '.evolution_state == "running" and .generation >= 4'

# Stopped: the run ends after its generation in progress; Start is possible again.
printf '%s\nclick Stop\nwait_until stopped timeout 60\nframes 30\n' "$start" >"$WORK/stop.txt"
expect_success "$WORK/tiny.gac.json" --script "$WORK/stop.txt" --dump-state "$WORK/stopped.json" --screenshot "$WORK/stopped.png"
expect_true "$WORK/stopped.json" '.evolution_state == "finished" and (.evolution_running | not)'
expect_true "$WORK/stopped.json" '.generation >= 1 and (.best_fitness | type) == "number"'
# Stopped, the best individual's animation still plays.
expect_true "$WORK/stopped.json" '(.shown_bodies | length) == 2'
echo "ok"
