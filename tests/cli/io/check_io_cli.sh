#!/usr/bin/env bash
# End-to-end checks of the project-file commands: check_io_cli.sh GAC_BINARY CASE WORK_DIR SOURCE_DIR
set -u
gac=$1
case_name=$2
work=$3
source_dir=$4
appendix=$source_dir/tests/data/thesis-appendix
rm -rf "$work"
mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }
# run EXPECTED_EXIT COMMAND...: runs the command, keeps stdout in $out and stderr in $err.
run() {
  local expected=$1
  shift
  "$@" >"$work/stdout" 2>"$work/stderr"
  local code=$?
  out=$(cat "$work/stdout")
  err=$(cat "$work/stderr")
  [[ $code == "$expected" ]] || fail "'$*' exited $code, expected $expected; stdout: $out; stderr: $err"
}
contains() { grep -qF -- "$2" <<<"$1" || fail "expected to find '$2' in: $1"; }

# A small project with two problems on known lines.
write_bad_project() {
  cat >"$1" <<'JSON'
{
  "format_version": 1,
  "structure": {
    "bodies": [
      {"name": "A", "mass": -1, "position": [0, 0.5, 0]},
      {"name": "A", "position": [2, 0.5, 0]}
    ]
  }
}
JSON
}

case $case_name in
  help)
    for command in validate convert info; do
      run 0 "$gac" $command --help
      contains "$out" "Usage:"
    done
    run 0 "$gac" --help
    contains "$out" "validate"
    ;;
  validate-valid)
    run 0 "$gac" validate "$appendix"
    contains "$out" "$appendix: valid (3 bodies, 2 joints, genome length 3, 0 warnings)"
    ;;
  validate-invalid)
    write_bad_project "$work/bad.gac.json"
    run 1 "$gac" validate "$work/bad.gac.json"
    contains "$out" "$work/bad.gac.json:5: /structure/bodies/0/mass: body \"A\": mass must be positive, got -1"
    contains "$out" "$work/bad.gac.json:6: /structure/bodies/1/name: duplicate body name \"A\""
    contains "$out" "$work/bad.gac.json: invalid (2 errors, 0 warnings)"
    ;;
  validate-start-overlap)
    # A box resized about its centre into the ground, and a ball dropped into it: each a
    # warning at the line of the body's position; the project stays valid.
    cat >"$work/sunk.gac.json" <<'JSON'
{
  "format_version": 1,
  "structure": {
    "bodies": [
      {"name": "Box1",
       "position": [0, 0.5, 0], "half_extents": [0.5, 1.3, 0.5]},
      {"name": "Ball", "shape": "sphere", "radius": 0.5,
       "position": [0.8, 1.5, 0]}
    ]
  }
}
JSON
    run 0 "$gac" validate "$work/sunk.gac.json"
    contains "$out" "$work/sunk.gac.json:6: /structure/bodies/0/position: warning: body \"Box1\" starts 0.8 inside the ground"
    contains "$out" "$work/sunk.gac.json:8: /structure/bodies/1/position: warning: body \"Ball\" starts 0.2 inside body \"Box1\", which no joint connects it to"
    contains "$out" "$work/sunk.gac.json: valid (2 bodies, 0 joints, genome length 0, 2 warnings)"
    ;;
  validate-many)
    write_bad_project "$work/bad.gac.json"
    run 1 "$gac" validate "$appendix" "$work/bad.gac.json" "$work/missing"
    contains "$out" "$appendix: valid"
    contains "$out" "$work/bad.gac.json: invalid (2 errors"
    contains "$out" "$work/missing:0: no such file or folder"
    contains "$out" "$work/missing: invalid (1 error, 0 warnings)"
    ;;
  validate-usage)
    run 2 "$gac" validate
    contains "$err" "PATH is required"
    run 2 "$gac" validate --no-such-flag "$appendix"
    ;;
  validate-samples)
    run 0 "$gac" validate "$source_dir"/samples/*
    [[ $(grep -c ": valid (" <<<"$out") -ge 8 ]] || fail "expected 8 valid samples: $out"
    ;;
  convert-round-trip)
    run 0 "$gac" convert "$appendix" "$work/leg.gac.json"
    contains "$out" "wrote $work/leg.gac.json"
    run 0 "$gac" convert "$work/leg.gac.json" "$work/xml1"
    run 0 "$gac" convert "$work/xml1" "$work/leg2.gac.json"
    run 0 "$gac" convert "$work/leg2.gac.json" "$work/xml2"
    cmp -s "$work/leg.gac.json" "$work/leg2.gac.json" || fail "JSON differs after a round trip"
    for file in Structure.xml Phenotype.xml Application_inputs.xml; do
      cmp -s "$work/xml1/$file" "$work/xml2/$file" || fail "$file differs after JSON -> XML -> JSON -> XML"
    done
    ls "$work/xml1" | grep -q tmp && fail "temporary files left behind: $(ls "$work/xml1")"
    run 0 "$gac" validate "$work/xml2"
    ;;
  convert-invalid)
    write_bad_project "$work/bad.gac.json"
    run 1 "$gac" convert "$work/bad.gac.json" "$work/out"
    contains "$err" "mass must be positive"
    contains "$err" "not converted"
    [[ -e $work/out ]] && fail "output written for an invalid project"
    run 2 "$gac" convert "$appendix"
    ;;
  info-text)
    run 0 "$gac" info "$appendix"
    contains "$out" "bodies:            3 (0 static)"
    contains "$out" "revolute joints:   1 (DOF 1)"
    contains "$out" "controlled joints: 1 (Leg_1_pitch)"
    contains "$out" "genome length:     3 (1 controlled joints x 3 x 1 time steps)"
    contains "$out" "total mass:        6.5 kg"
    contains "$out" "duration:          5 s"
    ;;
  info-json)
    run 0 "$gac" info "$appendix" --json
    for expected in '"bodies": 3' '"dof": 1' '"fixed_joints": 1' '"genome_length": 3' '"total_mass": 6.5' \
                    '"duration": 5.0' '"controlled_joints": [' '"Leg_1_pitch"'; do
      contains "$out" "$expected"
    done
    ;;
  info-invalid)
    write_bad_project "$work/bad.gac.json"
    run 1 "$gac" info "$work/bad.gac.json"
    contains "$err" "$work/bad.gac.json:5: /structure/bodies/0/mass"
    ;;
  *) fail "unknown case $case_name" ;;
esac
echo "ok: $case_name"
