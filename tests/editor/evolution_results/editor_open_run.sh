# Open run... plays the best of a run directory (here one `gac evolve` wrote) made from the
# open document, and Continue run resumes that run in the editor, as `gac evolve --resume`
# would; a run of another character is refused with a message.
source "$(dirname "$0")/results_lib.sh"
tiny_sample "$WORK/tiny.gac.json"
RUN="$WORK/run"
expect_gac evolve "$WORK/tiny.gac.json" --out "$RUN" --generations 2 --quiet
# The run ended at its 2 generations; allow it more, as a user extending a run would.
jq '.evolution.ga.number_of_generations = 100000' "$RUN/project.gac.json" >"$WORK/more.json"
mv "$WORK/more.json" "$RUN/project.gac.json"
cat >"$WORK/open.txt" <<SCRIPT
click Evolution
frames 2
click Run
frames 2
click Open run...
frames 2
type $RUN
frames 1
click Open run
frames 20
SCRIPT
# The best is simulated on the preview worker: wait for its animation, however fast frames are.
{ cat "$WORK/open.txt"; echo "wait_until playing timeout 60"; } >"$WORK/play.txt"
{ cat "$WORK/play.txt"; cat <<SCRIPT
click Continue run
wait_until generation 3 timeout 60
SCRIPT
} >"$WORK/continue.txt"
expect_success "$WORK/tiny.gac.json" --script "$WORK/play.txt" --dump-state "$WORK/opened.json"
expect_true "$WORK/opened.json" '.shown_individual == "loaded" and .playback_duration > 4.9'
same_numbers "$WORK/opened.json" .shown_genome "$RUN/best.genome.json" .genome ||
  fail "Open run... does not play the run's best genome"
expect_true "$WORK/opened.json" ".run_directory == \"$RUN\""
expect_success "$WORK/tiny.gac.json" --script "$WORK/continue.txt" --dump-state "$WORK/continued.json"
expect_true "$WORK/continued.json" '.generation >= 3 and .run_directory == "'"$RUN"'"'
[ "$(jq -r .generations "$RUN/summary.json")" -ge 3 ] || fail "the continued run did not write its generations"
expect_gac replay "$RUN"

# Another character's run is not played on this one.
jq '.structure.bodies[1].mass = 2' "$WORK/tiny.gac.json" >"$WORK/other.gac.json"
expect_success "$WORK/other.gac.json" --script "$WORK/open.txt" --dump-state "$WORK/refused.json" --screenshot "$WORK/refused.png"
expect_true "$WORK/refused.json" '.shown_individual != "loaded"'
expect_true "$WORK/refused.json" '.error_message | contains("was evolved from another character or task")'
echo "ok"
