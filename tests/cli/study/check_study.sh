#!/usr/bin/env bash
# End-to-end checks of `gac study`:
#   check_study.sh GAC_BINARY CASE WORK_DIR SAMPLES_DIR
set -u
gac=$1
case_name=$2
work=$3
samples=$4
rm -rf "$work"
mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }
command -v jq >/dev/null || fail "jq is not installed"

# Runs gac, expecting exit code $1 and stderr holding $2; the rest are gac's arguments.
expect_refusal() {
  local want_code=$1 want_message=$2
  shift 2
  local err code
  err=$("$gac" "$@" 2>&1 >/dev/null); code=$?
  [[ $code == "$want_code" ]] || fail "gac $* exit $code, want $want_code: $err"
  grep -qF -- "$want_message" <<<"$err" || fail "gac $* says \"$err\", want \"$want_message\""
}

case $case_name in
  results)
    out="$work/out"
    stdout=$("$gac" study "$samples/1dof" "$samples/3dof" --seeds 2 --max-evaluations 150 --budget-seconds 0 \
      --out "$out") || fail "study exit $?"
    results="$out/results.json"
    # 2 projects x 2 seeds, in order, each run in DIR/<project>/seed<K>.
    [[ $(jq '.projects | length' "$results") == 2 ]] || fail "want 2 projects: $(jq -c '.projects[].name' "$results")"
    [[ $(jq -r '[.projects[].name] | join(",")' "$results") == "1dof,3dof" ]] || fail "project names"
    [[ $(jq '[.projects[].runs | length] | join(",")' "$results") == '"2,2"' ]] || fail "want 2 runs per project"
    [[ $(jq -r '[.projects[].runs[].seed] | join(",")' "$results") == "1,2,1,2" ]] || fail "seeds"
    # Every run's numbers are its summary.json's.
    for p in 0 1; do
      for r in 0 1; do
        run=".projects[$p].runs[$r]"
        name=$(jq -r ".projects[$p].name" "$results")
        seed=$(jq -r "$run.seed" "$results")
        dir=$(jq -r "$run.directory" "$results")
        [[ $dir == "$out/$name/seed$seed" ]] || fail "run directory $dir"
        summary="$dir/summary.json"
        [[ -s $summary ]] || fail "no $summary"
        for key in final_error_percent evaluations generations best_fitness wall_seconds evaluations_per_second; do
          a=$(jq "$run.$key" "$results"); b=$(jq ".$key" "$summary")
          [[ $a != null && $a == "$b" ]] || fail "$name seed $seed: $key $a in results.json, $b in summary.json"
        done
        [[ $(jq ".seed" "$summary") == "$seed" ]] || fail "$summary seed"
        jq -e "$run.evaluations >= 150" "$results" >/dev/null || fail "$name seed $seed stopped before 150 evaluations"
        [[ $(jq -r "$run.end" "$results") == "evaluation budget" ]] || fail "$name seed $seed end: $(jq "$run.end" "$results")"
      done
    done
    # 1dof has no upright body; 3dof's is its torso, measured.
    [[ $(jq -c '[.projects[0].runs[].upright_body]' "$results") == '[null,null]' ]] || fail "1dof upright body"
    [[ $(jq -c '[.projects[0].runs[].walks_upright]' "$results") == '[null,null]' ]] || fail "1dof walks_upright"
    [[ $(jq -c '[.projects[1].runs[].upright_body]' "$results") == '["torso","torso"]' ]] || fail "3dof upright body"
    jq -e '[.projects[1].runs[] | (.worst_tilt_deg >= 0) and (.walks_upright | type == "boolean")] | all' \
      "$results" >/dev/null || fail "3dof tilt: $(jq -c '[.projects[1].runs[] | [.worst_tilt_deg, .walks_upright]]' "$results")"
    [[ $(jq '.projects[0].aggregate.runs' "$results") == 2 ]] || fail "aggregate runs"
    [[ $(jq '.projects[0].aggregate.upright' "$results") == null ]] || fail "1dof aggregate upright"
    [[ $(jq '.projects[0].budget.evaluations' "$results") == 150 ]] || fail "budget"
    [[ $(jq '.projects[0].budget.seconds' "$results") == null ]] || fail "budget seconds"
    [[ $(jq -r '.command_line' "$results") == "$gac study $samples/1dof $samples/3dof --seeds 2 --max-evaluations 150 --budget-seconds 0 --out $out" ]] \
      || fail "command line: $(jq -r '.command_line' "$results")"
    # The table: a header with the command and one row per project.
    md="$out/results.md"
    grep -qF -- "cores: \`$gac study $samples/1dof" "$md" || fail "results.md header: $(head -3 "$md")"
    [[ $(grep -c '^| 1dof | 2 | [0-2]/2 |' "$md") == 1 ]] || fail "no 1dof row: $(cat "$md")"
    [[ $(grep -c '^| 3dof | 2 | [0-2]/2 |' "$md") == 1 ]] || fail "no 3dof row: $(cat "$md")"
    grep -q '^| 1dof |.*| n/a |' "$md" || fail "1dof upright is not n/a: $(grep '^| 1dof' "$md")"
    grep -q '^| 3dof |.*| [0-2]/2 |.*| 150 evaluations |$' "$md" || fail "3dof row: $(grep '^| 3dof' "$md")"
    # One progress line per run; the run directories are gac evolve's.
    [[ $(grep -c ' seed [12]: final error ' <<<"$stdout") == 4 ]] || fail "progress lines: $stdout"
    "$gac" replay "$out/3dof/seed2" >/dev/null || fail "replay of a study run differs from its summary.json"
    ls "$out"/results.*.* >/dev/null 2>&1 && fail "temporary file left behind"
    ;;
  bad-input)
    out="$work/out"
    expect_refusal 1 "$work/nowhere" study "$work/nowhere" --seeds 1 --max-evaluations 10 --out "$out"
    expect_refusal 1 "--seeds must be at least 1, got 0" study "$samples/1dof" --seeds 0 --max-evaluations 10 --out "$out"
    expect_refusal 1 "--budget-seconds must be 0 (unlimited) or more, got -5" \
      study "$samples/1dof" --seeds 1 --budget-seconds -5 --out "$out"
    expect_refusal 1 "has no budget" study "$samples/1dof" --seeds 1 --budget-seconds 0 --out "$out"
    expect_refusal 1 "has no budget" study "$samples/1dof" --seeds 1 --out "$out"
    expect_refusal 1 "project budget in \"$samples/1dof=-3\"" study "$samples/1dof=-3" --seeds 1 --out "$out"
    expect_refusal 1 "--max-evaluations must be at least 1" study "$samples/1dof" --seeds 1 --max-evaluations 0 --out "$out"
    expect_refusal 1 "--operators needs --max-evaluations" study "$samples/1dof" --seeds 1 --budget-seconds 5 --operators --out "$out"
    expect_refusal 1 "--operators studies one project, got 2" \
      study "$samples/1dof" "$samples/3dof" --seeds 1 --max-evaluations 10 --operators --out "$out"
    expect_refusal 1 "two projects are named 1dof" study "$samples/1dof" "$samples/1dof" --seeds 1 --max-evaluations 10 --out "$out"
    expect_refusal 1 "cannot be combined with --optimisers" \
      study "$samples/1dof" --seeds 1 --max-evaluations 10 --operators --optimisers ga,cmaes --out "$out"
    expect_refusal 1 "two projects are named 1dof-ga" \
      study "$samples/1dof" --seeds 1 --max-evaluations 10 --optimisers ga,ga --out "$out"
    expect_refusal 2 "--optimisers" study "$samples/1dof" --seeds 1 --max-evaluations 10 --optimisers ga,pso --out "$out"
    expect_refusal 2 "--seeds is required" study "$samples/1dof" --max-evaluations 10 --out "$out"
    expect_refusal 2 "" study "$samples/1dof" --seeds many --max-evaluations 10 --out "$out"
    [[ ! -e $out ]] || fail "bad input created $out"
    ;;
  existing)
    out="$work/out"
    mkdir -p "$out/3dof/seed2"
    expect_refusal 1 "$out/3dof/seed2 already exists" \
      study "$samples/1dof" "$samples/3dof" --seeds 2 --max-evaluations 150 --budget-seconds 0 --out "$out"
    # Refused before anything ran.
    [[ ! -e $out/1dof && ! -e $out/results.json ]] || fail "a run started before the refusal"
    # --first-seed moves the runs past it: seeds 3 and 4 (the 1dof alone, one generation each).
    quiet=$("$gac" study "$samples/1dof" --seeds 2 --first-seed 3 --max-evaluations 1 --out "$out" --quiet) \
      || fail "exit $?"
    [[ -z $quiet ]] || fail "--quiet printed: $quiet"
    [[ -s $out/1dof/seed3/summary.json && -s $out/1dof/seed4/summary.json ]] || fail "no seed3/seed4 runs"
    [[ $(jq -c '[.projects[0].runs[].generations]' "$out/results.json") == "[1,1]" ]] || fail "--max-evaluations 1"
    [[ $(jq -r '[.projects[0].runs[].seed] | join(",")' "$out/results.json") == "3,4" ]] || fail "seeds"
    # A second study into the same directory is refused (naming the run).
    expect_refusal 1 "$out/1dof/seed3 already exists" study "$samples/1dof" --seeds 1 --first-seed 3 --max-evaluations 1 --out "$out"
    ;;
  optimisers)
    # Each project under the GA and CMA-ES: a row each, named for the optimiser, and each
    # run is the one `gac evolve --optimiser` makes with that seed.
    out="$work/out"
    "$gac" study "$samples/1dof" --seeds 1 --first-seed 3 --max-evaluations 40 --optimisers ga,cmaes --threads 2 \
      --out "$out" --quiet || fail "exit $?"
    results="$out/results.json"
    [[ $(jq -r '[.projects[].name] | join(",")' "$results") == "1dof-ga,1dof-cmaes" ]] || fail "project names"
    grep -q '^| 1dof-cmaes |' "$out/results.md" || fail "results.md has no 1dof-cmaes row"
    for optimiser in ga cmaes; do
      # The study's run ended after the generation that reached 40 evaluations: so many generations here.
      generations=$(jq ".generations" "$out/1dof-$optimiser/seed3/summary.json")
      "$gac" evolve "$samples/1dof" --out "$work/again-$optimiser" --seed 3 --optimiser $optimiser --threads 1 \
        --generations "$generations" --quiet || fail "evolve $optimiser exit $?"
      a=$(jq ".best_fitness" "$out/1dof-$optimiser/seed3/summary.json"); b=$(jq ".best_fitness" "$work/again-$optimiser/summary.json")
      [[ $a == "$b" ]] || fail "$optimiser: study best $a, gac evolve --optimiser $optimiser best $b"
    done
    a=$(jq ".best_fitness" "$out/1dof-ga/seed3/summary.json"); b=$(jq ".best_fitness" "$out/1dof-cmaes/seed3/summary.json")
    [[ $a != "$b" ]] || fail "the GA and CMA-ES rows ran the same search ($a)"
    ;;
  operators)
    out="$work/out"
    # The 1dof with 8 individuals: 12 combinations x 2 generations stay short.
    mkdir -p "$work/small-1dof"
    jq '.evolution.ga.number_of_individuals = 8' "$samples/1dof/1dof.gac.json" >"$work/small-1dof/small-1dof.gac.json"
    "$gac" study "$work/small-1dof" --seeds 1 --first-seed 4 --max-evaluations 17 --operators --out "$out" --quiet || fail "exit $?"
    ops="$out/operators.json"
    [[ $(jq '.combinations | length' "$ops") == 12 ]] || fail "want 12 combinations"
    [[ $(jq -r '[.combinations[].name] | unique | length' "$ops") == 12 ]] || fail "combination names repeat"
    jq -e '[.combinations[] | .name == "\(.selection)-\(.crossover)-\(.mutation)"] | all' "$ops" >/dev/null \
      || fail "combination names"
    jq -e '.combinations[] | select(.name == "roulette-fitness-proportioned-static")' "$ops" >/dev/null \
      || fail "no roulette-fitness-proportioned-static"
    [[ $(jq -r '.project.name' "$ops") == small-1dof ]] || fail "project name"
    for name in $(jq -r '.combinations[].name' "$ops"); do
      summary="$out/operators/$name/seed4/summary.json"
      [[ -s $summary ]] || fail "no $summary"
      run=".combinations[] | select(.name == \"$name\") | .runs[0]"
      for key in seed final_error_percent evaluations; do
        a=$(jq "$run.$key" "$ops")
        [[ $a == "$(jq ".$key" "$summary")" ]] || fail "$name: $key $a in operators.json"
      done
      # 16 in the first generation, then 7 new (one elite kept): the second reaches 17.
      [[ $(jq .generations "$summary") == 2 ]] || fail "$name: $(jq .generations "$summary") generations"
      jq -e "$run.end == \"evaluation budget\"" "$ops" >/dev/null || fail "$name end"
    done
    # The combination is the one run: its project says so.
    grep -q '"selection": "roulette"' "$out/operators/roulette-blend-dynamic/seed4/project.gac.json" || fail "selection"
    grep -q '"crossover": "blend"' "$out/operators/roulette-blend-dynamic/seed4/project.gac.json" || fail "crossover"
    grep -q '"mutation_mode": "static"' "$out/operators/category-linear-static/seed4/project.gac.json" || fail "mutation"
    [[ $(grep -c '^| \(roulette\|category\) | [a-z-]* | \(static\|dynamic\) | 1 | ' "$out/operators.md") == 12 ]] \
      || fail "operators.md rows: $(cat "$out/operators.md")"
    ;;
  *) fail "unknown case $case_name" ;;
esac
echo "PASS: $case_name"
