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
    contains "$out" "$appendix/Structure.xml:51: Limits: warning: joint \"Leg_1_pitch\": the initial pose (angle 0) is outside the limits [5, 60] degrees"
    contains "$out" "$appendix: valid (3 bodies, 2 joints, genome length 3, 1 warning)"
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
  validate-run-rules)
    # Every rule `gac simulate` and `gac evolve` rely on before their first step, broken one
    # at a time in a copy of the 1dof sample: `gac validate` refuses the copy at the file and
    # line of the broken value, and `gac simulate` refuses it with the same message.
    sample=$source_dir/samples/1dof/1dof.gac.json
    gait='.task.controller.kind = "gait" | '
    # broken NAME JQ_EDIT LINE_TEXT MESSAGE: the first line holding LINE_TEXT (the last with
    # "last:" before it; N lines further with "+N:" or "-N:", e.g. an array's element or an
    # object's opening brace) is the one the message must name.
    broken() {
      local file=$work/$1.gac.json
      jq "$2" "$sample" >"$file" || fail "jq '$2'"
      local line pick=head text=$3 offset=0
      [[ $text == last:* ]] && pick=tail text=${text#last:}
      if [[ $text =~ ^([+-][0-9]+):(.*)$ ]]; then offset=${BASH_REMATCH[1]} text=${BASH_REMATCH[2]}; fi
      line=$(grep -nF -- "$text" "$file" | $pick -1 | cut -d: -f1)
      [[ -n $line ]] && line=$((line + offset))
      [[ -n $line ]] || fail "$1: no line holds '$3'"
      run 1 "$gac" validate "$file"
      grep -F -- "$file:$line: " <<<"$out" | grep -qF -- "$4" || fail "$1: expected '$file:$line: ... $4' in: $out"
      run 1 "$gac" simulate "$file" --random-genome 1
      grep -F -- "$file:$line: " <<<"$err" | grep -qF -- "$4" || fail "$1: simulate: expected '$4' at line $line in: $err"
    }
    broken step-long '.scene.physics_step = 0.5' '"physics_step"' 'physics step must be in (0, 0.1] seconds, got 0.5'
    broken step-zero '.scene.physics_step = 0' '"physics_step"' 'physics step must be in (0, 0.1] seconds, got 0'
    broken iterations-many '.scene.solver_iterations = 100000' '"solver_iterations"' 'solver iterations must be in [1, 1000], got 100000'
    broken iterations-none '.scene.solver_iterations = 0' '"solver_iterations"' 'solver iterations must be in [1, 1000], got 0'
    broken control-interval '.scene.control_interval = -1' '"control_interval"' 'control interval must be positive'
    broken blow-up '.scene.blow_up_speed = 0' '"blow_up_speed"' 'blow-up speed must be positive'
    broken restitution '.scene.ground_restitution = 2' '"ground_restitution"' 'ground restitution must lie in [0, 1]'
    broken static-in-joint '.structure.bodies[0].is_static = true' '"body0"' 'static body "rear_block" cannot be part of a character'
    broken duplicate-body '.structure.bodies[1].name = "rear_block"' 'last:"name": "rear_block"' 'duplicate body name "rear_block"'
    broken box-size '.structure.bodies[1].half_extents = [0, 0.4, 1]' 'last:"half_extents": [' 'size must be positive'
    broken mass '.structure.bodies[1].mass = 0' '"mass": 0' 'mass must be positive, got 0'
    broken orientation '.structure.bodies[0].orientation = {"angle_deg": 30, "axis": [1e-12, 0, 0]}' '"axis": [' 'orientation axis has zero length'
    broken hinge-axis '.structure.hinges[0].axis = [0, 0, 0]' 'last:"axis": [' 'axis has zero length'
    broken hinge-body '.structure.hinges[0].body1 = "ghost"' '"body1"' 'no body named "ghost"'
    broken hinge-force '.structure.hinges[0].max_force = -5' '"max_force"' 'max force must be positive'
    broken hinge-limits '.structure.hinges[0].limit_low_deg = 100' '"limit_low_deg"' 'low limit 100 is above high limit 90'
    broken loop '.structure.fixed_joints = [{"name": "weld", "body0": "rear_block", "body1": "front_block"}]' '-1:"name": "weld"' 'closes a loop'
    broken time-step '.task.time_steps = [0]' '+1:"time_steps"' 'time step 1 duration must be positive'
    broken controlled-twice '.task.controlled_joints = ["middle_pitch", "middle_pitch"]' '+2:"controlled_joints"' 'joint "middle_pitch" is controlled twice'
    broken controlled-missing '.task.controlled_joints = ["ghost"]' '+1:"controlled_joints"' 'controlled joint "ghost" names no revolute joint'
    broken foot '.task.foot_bodies = ["ghost"]' '+1:"foot_bodies"' 'foot body names a missing body "ghost"'
    broken standard-distance '.task.standard_distance = 0' '"standard_distance"' 'standardizing distance must be positive'
    broken penalty-interval '.task.penalty_check_interval = 0' '"penalty_check_interval"' 'penalty check interval must be positive'
    broken key-pose '.task.key_poses = [{"time": 6, "targets": [{"body": "front_block", "position": [0, 0, 0]}]}]' '"time": 6' 'time 6 s is outside (0, 5] s'
    broken key-pose-body '.task.key_poses = [{"time": 2, "targets": [{"body": "ghost", "position": [0, 0, 0]}]}]' '"body": "ghost"' 'names a missing body "ghost"'
    broken upright '.task.upright = [{"body": "front_block", "max_tilt_deg": 0, "min_height": 0}]' '"max_tilt_deg"' "max tilt must be in (0, 180] degrees"
    broken energy-weight '.task.energy_weights = {"front_block": -1}' '"front_block": -1' 'energy weight of body "front_block" must not be negative'
    broken position-goal '.task.body_position_goals = [{"body": "ghost", "target": [0, 0, 1]}]' '"body": "ghost"' 'names a missing body "ghost"'
    broken tracking-gain "$gait"'.task.controller.tracking_gain = -1' '"tracking_gain"' 'tracking gain must not be negative, got -1'
    broken ramp "$gait"'.task.controller.ramp_seconds = -1' '"ramp_seconds"' 'ramp time must not be negative, got -1'
    broken mirrored-missing "$gait"'.task.controller.mirrored = [{"left": "middle_pitch", "right": "ghost"}]' '"right": "ghost"' 'mirrored joint "ghost" names no revolute joint'
    broken mirrored-self "$gait"'.task.controller.mirrored = [{"left": "middle_pitch", "right": "middle_pitch"}]' '"right": "middle_pitch"' 'a joint cannot mirror itself'
    broken balance-body "$gait"'.task.controller.balance.body = "ghost"' '"body": "ghost"' 'balance body "ghost" is not a moving body'
    broken balance-gain "$gait"'.task.controller.balance.body = "front_block" | .task.controller.balance.max_gain = 0' '"max_gain"' 'the largest balance gain must be positive'
    broken genotype '.evolution.ga.genotype_dimension = 7' '"genotype_dimension"' 'genotype_dimension is 7 but the task needs 3'
    broken gene-range '.evolution.ga.gene_ranges.amplitude_deg = {"min": 10, "max": 5}' '"min": 10' 'gene ranges: amplitude min 10 is above max 5'
    broken joint-gene-range '.evolution.ga.joint_gene_ranges = {"ghost": {}}' '"ghost"' 'gene ranges name a missing revolute joint "ghost"'
    broken mutation-range '.evolution.ga.mutation_range = 0' '"mutation_range"' 'mutation_range must lie in (0, 1], got 0'
    broken population '.evolution.ga.number_of_individuals = 1' '"number_of_individuals"' 'must be at least 2, got 1'
    broken cmaes-step '.evolution.cmaes.initial_step_size = 0' '"initial_step_size"' 'CMA-ES initial_step_size must lie in (0, 1]'
    # A start state file that is not there: named by its path, as `gac evolve` names it.
    jq '.evolution.load_environment = true | .evolution.load_environment_file = "missing.json"' "$sample" \
      >"$work/start-state.gac.json"
    run 1 "$gac" validate "$work/start-state.gac.json"
    contains "$out" "$work/missing.json:0: cannot open the file"
    ;;
  validate-run-rules-xml)
    # The same for the thesis triple: a rule broken in one of the three files is reported at
    # that file's line, by `gac validate` and by `gac simulate`.
    # broken NAME FILE SED_EDIT LINE_TEXT MESSAGE
    broken() {
      local folder=$work/$1
      mkdir -p "$folder"
      cp "$source_dir"/samples/1dof/{Structure,Phenotype,Application_inputs}.xml "$folder"/
      sed -i "$3" "$folder/$2" || fail "sed '$3'"
      local line
      line=$(grep -nF -- "$4" "$folder/$2" | head -1 | cut -d: -f1)
      [[ -n $line ]] || fail "$1: no line holds '$4'"
      run 1 "$gac" validate "$folder"
      grep -F -- "$folder/$2:$line: " <<<"$out" | grep -qF -- "$5" || fail "$1: expected '$folder/$2:$line: ... $5' in: $out"
      run 1 "$gac" simulate "$folder" --random-genome 1
      grep -F -- "$folder/$2:$line: " <<<"$err" | grep -qF -- "$5" || fail "$1: simulate: expected '$5' at line $line in: $err"
    }
    scene='s|</Application_inputs>|<Scene_physics>\n<Simulation physics_step="STEP" solver_iterations="ITER"/>\n</Scene_physics>\n</Application_inputs>|'
    broken step-long Application_inputs.xml "${scene/STEP/0.5}; s/ITER/10/" 'physics_step="0.5"' 'physics step must be in (0, 0.1] seconds, got 0.5'
    broken iterations-many Application_inputs.xml "${scene/STEP/0.004}; s/ITER/100000/" 'solver_iterations="100000"' 'solver iterations must be in [1, 1000], got 100000'
    broken static-in-joint Structure.xml '0,/<Mass value="1.0"\/>/s//<Mass value="1.0"\/><Static value="true"\/>/' 'actor0="rear_block"' 'static body "rear_block" cannot be part of a character'
    broken hinge-force Structure.xml 's/max_force="[^"]*"/max_force="-5"/; s/<Max_force value="[^"]*"/<Max_force value="-5"/' '-5' 'max force must be positive'
    broken mutation-range Application_inputs.xml 's/a_good_solution_value/mutation_range="0" a_good_solution_value/' 'mutation_range="0"' 'mutation_range must lie in (0, 1], got 0'
    broken genotype Application_inputs.xml 's/genotype_dimension="3"/genotype_dimension="7"/' 'genotype_dimension="7"' 'genotype_dimension is 7 but the task needs 3'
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
