#!/usr/bin/env bash
# End-to-end checks of `gac simulate` and `gac bench-sim` (also --fidelity):
#   check_simulate.sh GAC_BINARY CASE WORK_DIR SAMPLE_OR_SAMPLES_DIR
set -u
gac=$1
case_name=$2
work=$3
where=$4
mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }
json_field() { sed -n "s/.*\"$1\": \"\{0,1\}\([^\",]*\)\"\{0,1\}[,}]\{0,1\}$/\1/p" | head -1; }

case $case_name in
  sample)
    # Every sample simulates its whole task with a random genome without blowing up...
    out=$("$gac" simulate "$where" --random-genome 1 --json) || fail "simulate exit $?"
    [[ $(json_field blew_up <<<"$out") == false ]] || fail "blew up: $out"
    [[ $(json_field state_hash <<<"$out") =~ ^[0-9a-f]{16}$ ]] || fail "hash: $out"
    # 5 s at the sample's step (1/240 s, the humanoid's 1/120 s)
    step=$(jq '.scene.physics_step' "$where"/*.gac.json) || fail "no physics step in $where"
    steps=$(awk -v h="$step" 'BEGIN { printf "%d", 5 / h + 0.5 }')
    [[ $(json_field steps <<<"$out") == "$steps" ]] || fail "steps (expected $steps): $out"
    grep -q '"final_positions": {' <<<"$out" || fail "no final_positions: $out"
    violation=$(json_field max_joint_limit_violation_deg <<<"$out")
    awk -v v="$violation" 'BEGIN { exit !(v >= 0 && v < 5) }' || fail "limit violation $violation deg"
    # ... and bench-sim runs on it.
    out=$("$gac" bench-sim "$where" --evaluations 2 --threads 2 --json) || fail "bench-sim exit $?"
    [[ $(json_field threads <<<"$out") == 2 ]] || fail "bench threads: $out"
    [[ $(json_field blow_ups <<<"$out") == 0 ]] || fail "bench blow-ups: $out"
    awk -v e="$(json_field evaluations_per_second <<<"$out")" 'BEGIN { exit !(e > 0) }' || fail "bench: $out"
    ;;
  processes)
    # The same genome gives the same bits in separate processes; another genome does not.
    sample="$where/15dof-humanoid"
    a=$("$gac" simulate "$sample" --random-genome 4 --json | json_field state_hash) || fail "run a"
    b=$("$gac" simulate "$sample" --random-genome 4 --json | json_field state_hash) || fail "run b"
    c=$("$gac" simulate "$sample" --random-genome 5 --json | json_field state_hash) || fail "run c"
    [[ -n $a && $a == "$b" ]] || fail "hashes differ between processes: $a $b"
    [[ $a != "$c" ]] || fail "different genomes gave the same hash $a"
    # The text report prints the same 16 digits, leading zeros too (genome 19 on the 1dof
    # sample hashes to 0015...).
    json=$("$gac" simulate "$where/1dof" --random-genome 19 --json | json_field state_hash)
    [[ $json == 0* ]] || fail "the 1dof's genome 19 no longer hashes with a leading zero ($json): pick another"
    grep -qx "state hash: $json" <<<"$("$gac" simulate "$where/1dof" --random-genome 19)" || fail "text hash is not $json"
    # A genome file (either layout) gives the same result as the genes it holds.
    "$gac" simulate "$where/1dof" --genome /dev/null >/dev/null 2>&1 && fail "empty genome file accepted"
    echo '{"genome": [0.1, 0.9, 0.4]}' >"$work/object.json"
    echo '[0.1, 0.9, 0.4]' >"$work/list.json"
    x=$("$gac" simulate "$where/1dof" --genome "$work/object.json" --json | json_field state_hash)
    y=$("$gac" simulate "$where/1dof" --genome "$work/list.json" --json | json_field state_hash)
    [[ -n $x && $x == "$y" ]] || fail "genome layouts differ: $x $y"
    ;;
  state)
    sample="$where/7dof"
    rm -f "$work"/*.json
    "$gac" simulate "$sample" --random-genome 2 --seconds 2 --save-state "$work/end.json" --json >/dev/null || fail "save"
    grep -q '"format": "gac-environment-state"' "$work/end.json" || fail "state file: $(head -5 "$work/end.json")"
    [[ $(grep -c '"angle_rad"' "$work/end.json") == 7 ]] || fail "want 7 joints in the state file"
    a=$("$gac" simulate "$sample" --random-genome 3 --load-state "$work/end.json" --json | json_field state_hash)
    b=$("$gac" simulate "$sample" --random-genome 3 --load-state "$work/end.json" --json | json_field state_hash)
    c=$("$gac" simulate "$sample" --random-genome 3 --json | json_field state_hash)
    [[ -n $a && $a == "$b" ]] || fail "runs from a loaded state differ: $a $b"
    [[ $a != "$c" ]] || fail "loading the state changed nothing"
    # Saving right after loading (0 s simulated) gives the same state back, number for number.
    "$gac" simulate "$sample" --seconds 0.0001 --load-state "$work/end.json" --save-state "$work/again.json" >/dev/null \
      || fail "resave"
    diff <(grep -v '"time"' "$work/end.json") <(grep -v '"time"' "$work/again.json") >/dev/null \
      || fail "state changed on load/save: $(diff "$work/end.json" "$work/again.json" | head)"
    # With contacts, across processes: 0.5 s, save, load in a new process and go on 0.5 s
    # (the animation's clock continuing) writes the same file as 1 s in one go.
    kick="$where/7dof-ball-kick"
    "$gac" simulate "$kick" --random-genome 14 --seconds 0.5 --save-state "$work/half.json" >/dev/null || fail "half"
    grep -q '"body_a": "right_foot"' "$work/half.json" || fail "want the foot on the ball in the state file"
    "$gac" simulate "$kick" --random-genome 14 --seconds 0.5 --load-state "$work/half.json" --continue-animation \
      --save-state "$work/continued.json" >/dev/null || fail "continue"
    "$gac" simulate "$kick" --random-genome 14 --seconds 1 --save-state "$work/whole.json" >/dev/null || fail "whole"
    cmp -s "$work/continued.json" "$work/whole.json" \
      || fail "continued run differs: $(diff "$work/continued.json" "$work/whole.json" | head)"
    ;;
  trajectory)
    rm -f "$work/t.json"
    "$gac" simulate "$where/3dof" --random-genome 1 --trajectory "$work/t.json" >/dev/null || fail "exit $?"
    grep -q '"format": "gac-trajectory"' "$work/t.json" || fail "not a trajectory"
    [[ $(grep -c '"time":' "$work/t.json") == 301 ]] || fail "want 301 frames (5 s at 60 Hz + t=0)"
    ls "$work"/t.json.* >/dev/null 2>&1 && fail "temporary file left behind"
    ;;
  bad-input)
    err=$("$gac" simulate "$work/nowhere" 2>&1 >/dev/null); code=$?
    [[ $code == 1 ]] || fail "missing project exit $code"
    grep -q "nowhere" <<<"$err" || fail "message does not name the path: $err"
    echo '[0.5]' >"$work/short.json"
    err=$("$gac" simulate "$where/3dof" --genome "$work/short.json" 2>&1 >/dev/null); code=$?
    [[ $code == 1 ]] || fail "short genome exit $code"
    grep -q "short.json: genome has 1 genes, the project needs 15" <<<"$err" || fail "message: $err"
    printf '{\n  "format": "gac-environment-state",\n  "format_version": 1,\n  "time": 1,\n  "bodies": [\n    {"name": 3}\n  ]\n}\n' >"$work/broken.json"
    err=$("$gac" simulate "$where/3dof" --load-state "$work/broken.json" 2>&1 >/dev/null); code=$?
    [[ $code == 1 ]] || fail "broken state exit $code"
    grep -q "broken.json:6: /bodies/0/name: must be a string" <<<"$err" || fail "message: $err"
    grep -q "missing member \"joints\"" <<<"$err" || fail "message: $err"
    printf '{"format": "gac-environment-state",\n "format_version": 1,, }' >"$work/syntax.json"
    err=$("$gac" simulate "$where/3dof" --load-state "$work/syntax.json" 2>&1 >/dev/null); code=$?
    [[ $code == 1 ]] || fail "syntax error exit $code"
    grep -q "syntax.json:2: not valid JSON" <<<"$err" || fail "message: $err"
    "$gac" simulate "$where/1dof" --random-genome 1 --save-state "$work/1dof.json" >/dev/null || fail "save 1dof"
    err=$("$gac" simulate "$where/3dof" --load-state "$work/1dof.json" 2>&1 >/dev/null); code=$?
    [[ $code == 1 ]] || fail "foreign state exit $code"
    grep -q "1dof.json:0: /bodies/0: body \"rear_block\" is not a body of this structure" <<<"$err" || fail "message: $err"
    "$gac" simulate "$where/1dof" --genome "$work/short.json" --random-genome 1 >/dev/null 2>&1; code=$?
    [[ $code == 2 ]] || fail "--genome with --random-genome exit $code"
    "$gac" simulate "$where/1dof" --seconds -1 >/dev/null 2>&1; code=$?
    [[ $code == 1 ]] || fail "negative seconds exit $code"
    ;;
  bench)
    out=$("$gac" bench-sim "$where/5dof" --evaluations 3 --json) || fail "exit $?"
    for key in evaluations_per_second microseconds_per_step threads setup_microseconds; do
      grep -q "\"$key\"" <<<"$out" || fail "no $key in: $out"
    done
    "$gac" bench-sim "$where/5dof" --threads 0 >/dev/null 2>&1; code=$?
    [[ $code == 2 ]] || fail "--threads 0 exit $code"
    # --fidelity: the project's own setting keeps it; 1/30 s with one iteration does not.
    out=$("$gac" bench-sim "$where/5dof" --fidelity --genomes 6 --threads 2) || fail "fidelity exit $?: $out"
    grep -q "^fidelity kept" <<<"$out" || fail "fidelity: $out"
    grep -q "Spearman rank correlation of fitness" <<<"$out" || fail "fidelity: $out"
    out=$("$gac" bench-sim "$where/5dof" --fidelity --genomes 6 --physics-step 0.0333333333333 --solver-iterations 1)
    code=$?
    [[ $code == 1 ]] || fail "coarse setting exit $code"
    grep -q "FAIL worst joint-limit violation" <<<"$out" || fail "coarse setting: $out"
    grep -q "^fidelity NOT kept" <<<"$out" || fail "coarse setting: $out"
    "$gac" bench-sim "$where/5dof" --fidelity --genomes 1 >/dev/null 2>&1; code=$?
    [[ $code == 2 ]] || fail "--genomes 1 exit $code"
    # --genomes 0 --best: only the evolved genomes, each within 2x of its error at the reference.
    printf '[0.9, 0.9, 0.7]' >"$work/genome.json"
    out=$("$gac" bench-sim "$where/1dof" --fidelity --genomes 0 --best "$work/genome.json")
    code=$?
    [[ $code == 1 ]] || fail "--best far from the reference exit $code: $out"
    grep -q "FAIL $work/genome.json: final error 7.95 % here, 25.37 % at the reference" <<<"$out" || fail "--best: $out"
    grep -q "Spearman" <<<"$out" && fail "--genomes 0 compared random genomes: $out"
    out=$("$gac" bench-sim "$where/1dof" --fidelity --genomes 0 --best "$work/genome.json" --physics-step 0.00104166666667 \
      --solver-iterations 50) || fail "--best at the reference's own setting exit $?: $out"
    grep -q "^  ok   $work/genome.json" <<<"$out" || fail "--best at the reference's setting: $out"
    "$gac" bench-sim "$where/1dof" --fidelity --genomes 0 >/dev/null 2>&1; code=$?
    [[ $code == 2 ]] || fail "--genomes 0 without --best exit $code"
    out=$("$gac" bench-sim "$where/5dof" --evaluations 2 --valuation --solver-iterations 5 --json) || fail "valued exit $?"
    grep -q '"evaluations": 2' <<<"$out" || fail "valued: $out"
    ;;
  *) fail "unknown case $case_name" ;;
esac
echo "PASS: $case_name"
