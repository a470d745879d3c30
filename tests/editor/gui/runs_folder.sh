# The Run tab's Runs folder (editor/evolution/runs_folder.hpp): before the first Start it shows
# where runs will go (beside the document by default) and nothing is written; a folder typed
# there gets the run, not the document's folder; it is remembered for the document after a
# restart (the editor's settings, --config-dir), not for another document; emptied, it goes
# back to the default.
source "$(dirname "$0")/lib.sh"
cd "$WORK"
mkdir -p samples config
jq '.evolution.ga.number_of_individuals = 6 | .evolution.ga.first_generation_factor = 1
    | .evolution.ga.number_of_generations = 100000 | .evolution.ga.good_solution_value = -1
    | .evolution.ga.selection_rate = 0.2' "$REPO/samples/1dof/1dof.gac.json" >samples/tiny.gac.json
cp samples/tiny.gac.json samples/other.gac.json
open_run_tab='click Evolution
frames 2
click Run
frames 2'

# Shown before the first write.
printf '%s\nscreenshot %s\n' "$open_run_tab" "$WORK/shown.png" >shown.txt
expect_success samples/tiny.gac.json --config-dir config --script shown.txt --dump-state shown.json
expect_json shown.json .runs_folder "$WORK/samples/tiny.runs"
[ ! -e samples/tiny.runs ] || fail "showing the runs folder created it"
probe shown.png 830 60 1280 700 --not-blank

# A typed folder gets the run.
cat >evolve.txt <<SCRIPT
$open_run_tab
click Runs folder
key ctrl+a
type $WORK/my-runs
key enter
frames 2
click Start evolution
wait_until generation 1 timeout 60
click Stop
wait_until stopped timeout 60
frames 2
screenshot $WORK/evolved.png
SCRIPT
expect_success samples/tiny.gac.json --config-dir config --script evolve.txt --dump-state evolved.json
expect_json evolved.json .runs_folder "$WORK/my-runs"
run="$(json_value evolved.json .run_directory)"
[ "$(dirname "$run")" = "$WORK/my-runs" ] || fail "the run went to $run, not into $WORK/my-runs"
for file in project.gac.json log.csv best.genome.json summary.json; do
  [ -s "$run/$file" ] || fail "the run directory $run has no $file"
done
[ ! -e samples/tiny.runs ] || fail "the run wrote into the document's folder as well"

# Remembered for this document after a restart; another document keeps its default.
for name in restarted other forgotten; do printf '%s\nscreenshot %s\n' "$open_run_tab" "$WORK/$name.png" >"$name.txt"; done
expect_success samples/tiny.gac.json --config-dir config --script restarted.txt --dump-state restarted.json
expect_json restarted.json .runs_folder "$WORK/my-runs"
expect_success samples/other.gac.json --config-dir config --script other.txt --dump-state other.json
expect_json other.json .runs_folder "$WORK/samples/other.runs"

# Emptied: the default again, and forgotten.
cat >clear.txt <<SCRIPT
$open_run_tab
click Runs folder
key ctrl+a
key delete
key enter
frames 2
SCRIPT
expect_success samples/tiny.gac.json --config-dir config --script clear.txt --dump-state cleared.json
expect_json cleared.json .runs_folder "$WORK/samples/tiny.runs"
expect_success samples/tiny.gac.json --config-dir config --script forgotten.txt --dump-state forgotten.json
expect_json forgotten.json .runs_folder "$WORK/samples/tiny.runs"
echo "ok"
