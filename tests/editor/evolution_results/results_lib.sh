# Helpers of the evolution-results GUI tests, on top of the Evolution panel's helpers.
# Each test is `bash TEST.sh EDITOR PROBE WORKDIR SOURCE_DIR PNG_DIFF GAC`.
source "$(dirname "${BASH_SOURCE[0]}")/../evolution_gui/evolution_lib.sh"
GAC="$6"

# expect_gac ARGS...: the gac CLI, which must exit 0 (its output in $WORK/gac.out).
expect_gac() {
  "$GAC" "$@" >"$WORK/gac.out" 2>"$WORK/gac.err" || fail "gac $* exited with $?: $(cat "$WORK/gac.err")"
}

# same_numbers FILE_A FILTER_A FILE_B FILTER_B: two lists of numbers equal to 1e-9 (the dump
# writes 12 significant digits).
same_numbers() {
  jq -e -n --slurpfile a "$1" --slurpfile b "$3" \
    "(\$a[0] | $2) as \$x | (\$b[0] | $4) as \$y | (\$x | length) == (\$y | length) and (\$x | length) > 0
     and ([range(\$x | length) | (\$x[.] - \$y[.]) | fabs < 1e-9] | all)" >/dev/null
}

# start_run_lines RUN: script lines that open the Run tab, set the Runs folder to RUN (each run a new directory in it), start
# the evolution and wait for generation 2.
start_run_lines() {
  cat <<SCRIPT
click Evolution
frames 2
click Run
frames 2
click Runs folder
key ctrl+a
type $1
key enter
frames 1
click Start evolution
wait_until generation 2 timeout 60
SCRIPT
}

# kept_animation_lines KEPT: script lines that stop the run, keep the shown individual in
# the document, save it as KEPT and open Export animation....
kept_animation_lines() {
  printf '%s\n' "click Stop" "wait_until stopped timeout 60" "frames 2" "click Use shown individual" "frames 2" \
    "save $1" "click Export animation..." "frames 2"
}
