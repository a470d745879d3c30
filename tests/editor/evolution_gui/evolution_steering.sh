# Steering a run from the panel: a gene slider re-simulates a tweaked genome, "Inject into
# population" puts it in the runner's population, a locked gene keeps its value in later
# generations, a clicked population row is played.
source "$(dirname "$0")/evolution_lib.sh"
tiny_sample "$WORK/tiny.gac.json"
{ paused_on_genes_lines; cat <<SCRIPT
click Gene 1
frames 60
click Inject into population
frames 30
screenshot $WORK/genes.png
SCRIPT
} >"$WORK/inject.txt"
expect_success "$WORK/tiny.gac.json" --script "$WORK/inject.txt" --dump-state "$WORK/injected.json"
expect_true "$WORK/injected.json" '.shown_individual == "tweaked" and .injected_count == 1'
# The slider was clicked in its middle: gene 1 is about half its range.
expect_true "$WORK/injected.json" '.shown_genome[1] > 0.4 and .shown_genome[1] < 0.6'
expect_true "$WORK/injected.json" '(.shown_fitness | type) == "number" and (.shown_bodies | length) == 2'
expect_true "$WORK/injected.json" '.population_contains_shown and .evolution_state == "paused"'

{ paused_on_genes_lines; cat <<SCRIPT
click Gene 0
click Lock gene 0
click Run
click Resume
wait_until generation 5 timeout 60
click Pause
wait_until paused timeout 60
frames 90
click Population
frames 2
click Population row 3
frames 60
SCRIPT
} >"$WORK/lock.txt"
expect_success "$WORK/tiny.gac.json" --script "$WORK/lock.txt" --dump-state "$WORK/locked.json" --screenshot "$WORK/population.png"
expect_true "$WORK/locked.json" '(.locked_genes | length) == 1 and .locked_genes[0].index == 0'
expect_true "$WORK/locked.json" '.locked_genes[0].value > 0.4 and .locked_genes[0].value < 0.6'
# The lock never made the best worse (an elite it would worsen stays as it was) ...
expect_true "$WORK/locked.json" '.generation >= 5 and (.best_fitness_history | . as $h | [range(1; length)] | all($h[.] <= $h[. - 1]))'
# ... and every new individual holds it: row 3 of the paused population (bred after the lock)
# plays, re-simulated to the fitness the run gave it.
expect_true "$WORK/locked.json" '.shown_individual == "population_row" and .shown_row == 2'
expect_true "$WORK/locked.json" '.shown_genome[0] == .locked_genes[0].value'
expect_true "$WORK/locked.json" '.population_contains_shown and .shown_fitness == .population_fitness[2]'
echo "ok"
