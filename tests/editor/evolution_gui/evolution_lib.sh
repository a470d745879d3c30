# Helpers of the Evolution panel's GUI tests, on top of tests/editor/gui/lib.sh.
# Each test is `bash TEST.sh EDITOR PROBE WORKDIR SOURCE_DIR PNG_DIFF`.
source "$(dirname "${BASH_SOURCE[0]}")/../gui/lib.sh"
SOURCE_DIR="$4"
PNG_DIFF="$5"

# tiny_sample OUT: the 1dof sample with a tiny population that runs until stopped.
tiny_sample() {
  jq '.evolution.ga.number_of_individuals = 6 | .evolution.ga.first_generation_factor = 1
      | .evolution.ga.number_of_generations = 100000 | .evolution.ga.good_solution_value = -1
      | .evolution.ga.selection_rate = 0.2 | .evolution.ga.threads = 0' "$SOURCE_DIR/samples/1dof/1dof.gac.json" >"$1"
}

# differing_pixels A B X0 Y0 X1 Y1: how many pixels of that region differ between two PNGs.
differing_pixels() {
  "$PNG_DIFF" "$@" || fail "png_diff $* failed"
}

# paused_on_genes_lines: script lines that start an evolution, wait for generation 1, pause
# it and open the Genes tab.
paused_on_genes_lines() {
  printf '%s\n' "click Evolution" "click Start evolution" "click_at 1050 78" "wait_until generation 1 timeout 60" \
    "click Pause" "wait_until paused timeout 60" "click Genes" "frames 2"
}
