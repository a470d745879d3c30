#!/usr/bin/env bash
# End-to-end checks of `gac bench-ga`: check_bench_ga.sh GAC_BINARY CASE WORK_DIR
set -u
gac=$1
case_name=$2
work=$3
mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }
json_field() { sed -n "s/.*\"$1\": \"\{0,1\}\([^\",]*\)\"\{0,1\}[,}].*/\1/p"; }

case $case_name in
  json)
    out=$("$gac" bench-ga --problem sphere --dim 10 --population 100 --generations 150 --seed 3 --json) || fail "exit $?"
    for key in best_fitness evaluations best_genome population_hash; do
      grep -q "\"$key\"" <<<"$out" || fail "no $key in: $out"
    done
    best=$(json_field best_fitness <<<"$out")
    awk -v b="$best" 'BEGIN { exit !(b < 0.05) }' || fail "sphere-10 best $best is not < 0.05"
    [[ $(json_field evaluations <<<"$out") == 13610 ]] || fail "evaluations: $out"  # 200 + 149 * 90
    [[ $(json_field population_hash <<<"$out") =~ ^[0-9a-f]{16}$ ]] || fail "hash: $out"
    ;;
  threads)
    hashes=()
    for threads in 1 2 8; do
      out=$("$gac" bench-ga --problem rastrigin --dim 20 --population 50 --generations 40 --seed 11 \
            --selection roulette --crossover blend --threads $threads --json) || fail "exit $?"
      hashes+=("$(json_field population_hash <<<"$out")")
    done
    [[ ${hashes[0]} == "${hashes[1]}" && ${hashes[0]} == "${hashes[2]}" ]] || fail "hashes differ: ${hashes[*]}"
    ;;
  resume)
    rm -f "$work"/*
    args=(bench-ga --problem rastrigin --dim 12 --population 40 --generations 30 --seed 5 --json)
    unbroken=$("$gac" "${args[@]}") || fail "unbroken exit $?"
    "$gac" "${args[@]}" --generation-file "$work/gen.json" --log "$work/log.csv" --stop-after 13 >/dev/null || fail "first half"
    grep -q '"generation": 13,' "$work/gen.json" || fail "generation file not at generation 13"
    resumed=$("$gac" "${args[@]}" --resume "$work/gen.json" --generation-file "$work/gen.json" --log "$work/log.csv") || fail "resume exit $?"
    [[ $(json_field population_hash <<<"$resumed") == $(json_field population_hash <<<"$unbroken") ]] \
      || fail "resumed $resumed differs from unbroken $unbroken"
    [[ $(json_field evaluations <<<"$resumed") == $(json_field evaluations <<<"$unbroken") ]] || fail "evaluations"
    grep -q '"generation": 30,' "$work/gen.json" || fail "generation file not at generation 30"
    [[ $(head -1 "$work/log.csv") == "generation,best,mean,worst,mutation_probability,diversity,evaluations,seconds" ]] || fail "log header"
    [[ $(wc -l <"$work/log.csv") == 31 ]] || fail "log has $(wc -l <"$work/log.csv") lines, want header + 30"
    [[ $(cut -d, -f1 "$work/log.csv" | tail -n +2 | tr '\n' ' ') == "$(seq -s ' ' 1 30) " ]] || fail "log generations"
    ;;
  cmaes)
    # CMA-ES on the analytic problems: reaches 1e-8, same bits on 1 and 3 threads, resumes exactly.
    out=$("$gac" bench-ga --optimiser cmaes --problem ellipsoid --dim 10 --seed 2 --good-solution 1e-8 \
          --generations 100000 --json) || fail "exit $?"
    best=$(json_field best_fitness <<<"$out")
    awk -v b="$best" 'BEGIN { exit !(b <= 1e-8) }' || fail "ellipsoid-10 best $best is not <= 1e-8: $out"
    [[ $(json_field optimiser <<<"$out") == cmaes && $(json_field population <<<"$out") == 10 ]] || fail "fields: $out"
    args=(bench-ga --optimiser cmaes --problem rastrigin --dim 6 --generations 300 --seed 5 --json)
    one=$("$gac" "${args[@]}" --threads 1) || fail "one exit $?"
    three=$("$gac" "${args[@]}" --threads 3) || fail "three exit $?"
    [[ $(json_field population_hash <<<"$one") == $(json_field population_hash <<<"$three") ]] || fail "threads: $one / $three"
    (( $(json_field restarts <<<"$one") >= 1 )) || fail "no IPOP restart in 300 generations of rastrigin-6: $one"
    rm -f "$work"/*
    "$gac" "${args[@]}" --generation-file "$work/gen.json" --log "$work/log.csv" --stop-after 120 >/dev/null || fail "first half"
    resumed=$("$gac" "${args[@]}" --resume "$work/gen.json" --generation-file "$work/gen.json" --log "$work/log.csv") ||
      fail "resume exit $?"
    [[ $(json_field population_hash <<<"$resumed") == $(json_field population_hash <<<"$one") ]] || fail "resumed: $resumed"
    [[ $(head -1 "$work/log.csv") == "generation,best,mean,worst,mutation_probability,diversity,evaluations,seconds,sigma,restart" ]] ||
      fail "log header"
    [[ $(wc -l <"$work/log.csv") == 301 ]] || fail "log has $(wc -l <"$work/log.csv") lines, want header + 300"
    err=$("$gac" bench-ga --optimiser cmaes --sigma0 0 2>&1 >/dev/null); code=$?
    [[ $code == 1 ]] || fail "sigma0 0 exit $code"
    grep -q "command line:0: /evolution/cmaes/initial_step_size: CMA-ES initial_step_size must lie in (0, 1]" <<<"$err" || fail "message: $err"
    ;;
  bad-input)
    err=$("$gac" bench-ga --population 1 2>&1 >/dev/null); code=$?
    [[ $code == 1 ]] || fail "population 1 exit $code"
    grep -q "command line:0: /evolution/ga/number_of_individuals: population size (number_of_individuals) must be at least 2" <<<"$err" || fail "message: $err"
    echo '{"format": "gac-generation", "format_version": 1}' >"$work/broken.json"
    err=$("$gac" bench-ga --resume "$work/broken.json" 2>&1 >/dev/null); code=$?
    [[ $code == 1 ]] || fail "broken resume exit $code"
    grep -q "broken.json:1: /: missing member \"individuals\"" <<<"$err" || fail "message: $err"
    "$gac" bench-ga --dim 3 --generations 2 --generation-file "$work/three.json" >/dev/null || fail "dim 3"
    err=$("$gac" bench-ga --dim 4 --resume "$work/three.json" 2>&1 >/dev/null); code=$?
    [[ $code == 1 ]] || fail "wrong dimension exit $code"
    grep -q "three.json:0: the generation has genomes of 3 genes but the problem needs 4" <<<"$err" || fail "message: $err"
    "$gac" bench-ga --problem cube >/dev/null 2>&1; code=$?
    [[ $code == 2 ]] || fail "unknown problem exit $code"
    "$gac" bench-ga --study --selection roulette >/dev/null 2>&1; code=$?
    [[ $code == 2 ]] || fail "--study with a fixed operator exit $code"
    ;;
  study)
    out=$("$gac" bench-ga --study --problem sphere --dim 10 --population 100 --generations 150 --study-seeds 2 --seed 1) || fail "exit $?"
    [[ $(grep -cE '^(roulette|category) ' <<<"$out") == 12 ]] || fail "want 12 rows: $out"
    # Every combination solves sphere-10 (best < 0.05) in every run.
    [[ $(grep -cE ' 2/2 ' <<<"$out") == 12 ]] || fail "not all solved: $out"
    ;;
  *) fail "unknown case $case_name" ;;
esac
echo "PASS: $case_name"
