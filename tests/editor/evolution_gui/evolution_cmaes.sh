# CMA-ES from the editor: a document whose evolution.optimiser is cmaes shows CMA-ES's settings
# in the Settings tab (its population edited there reaches the run), runs lambda samples per
# generation into gac evolve's run directory, and reports sigma.
source "$(dirname "$0")/evolution_lib.sh"
tiny_sample "$WORK/ga.gac.json"
jq '.evolution.optimiser = "cmaes" | .evolution.cmaes.population = 5' "$WORK/ga.gac.json" >"$WORK/cmaes.gac.json"
cat >"$WORK/run.txt" <<SCRIPT
click Evolution
click Settings
frames 2
ctrl+click Population (lambda)
key ctrl+a
type 4
key enter
frames 2
screenshot $WORK/settings.png
click Run
click Start evolution
click_at 1050 78
wait_until generation 3 timeout 60
click Pause
wait_until paused timeout 60
frames 45
screenshot $WORK/run.png
SCRIPT
expect_success "$WORK/cmaes.gac.json" --script "$WORK/run.txt" --dump-state "$WORK/dump.json"
expect_true "$WORK/dump.json" '.optimiser == "cmaes" and .sigma > 0 and .sigma < 1'
expect_true "$WORK/dump.json" '.generation >= 3 and .population_size == 4 and .evaluations == 4 * .generation'
expect_true "$WORK/dump.json" '.evolution_state == "paused" and (.best_fitness | type) == "number"'
# The run directory is gac evolve's, with CMA-ES's state and the sigma column.
run="$(json_value "$WORK/dump.json" .run_directory)"
grep -q '"optimiser": "cmaes"' "$run/generation" || fail "the run's generation file holds no CMA-ES state"
head -1 "$run/log.csv" | grep -q ',sigma,restart$' || fail "log.csv has no sigma column"
echo "ok"
