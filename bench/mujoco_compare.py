#!/usr/bin/env python3
"""Evaluations per CPU second of MuJoCo and of `gac bench-sim` on the same humanoid, in one run.

MuJoCo rolls out the MJCF twin (bench/15dof-humanoid.mjcf.xml, written by
bench/humanoid_mjcf.py) for the project's 5 s at its physics step and at 1/240 s, one
thread, each evaluation driven by random sinusoids per joint (amplitude 0-45 deg, frequency
0-10 rad/s, phase 0-360 deg, the humanoid's gene ranges) turned into velocity targets every
control interval as GAC's thesis controller does; `gac bench-sim` runs its random genomes
through the project's own controller. Both make the humanoid fall within about a second, so
both spend most of the 5 s lying on the ground with many contacts. The ratio is GAC's CPU
time per evaluation over MuJoCo's, printed for each of MuJoCo's steps: only the one at the
project's step compares like with like. Skipped (exit 0, with a message) when the `mujoco`
module is missing (`pip install mujoco`).

Usage: mujoco_compare.py [--gac build/bin/gac] [--evaluations 20]
"""

import argparse
import json
import math
import pathlib
import subprocess
import sys
import time

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent
SAMPLE = ROOT / "samples" / "15dof-humanoid"
TWIN = HERE / "15dof-humanoid.mjcf.xml"
REFERENCE_STEP = 1 / 240  # s


def twin_is_current():
    sys.path.insert(0, str(HERE))
    import humanoid_mjcf

    project = json.loads((SAMPLE / "15dof-humanoid.gac.json").read_text())
    return humanoid_mjcf.build(project) == TWIN.read_text(), project


def random_controls(np, evaluations, steps, joints, physics_step, control_interval):
    rng = np.random.default_rng(1)
    per_control = max(1, round(control_interval / physics_step))
    dt = per_control * physics_step
    amplitude = np.radians(45.0) * rng.random((evaluations, 1, joints))
    frequency = 10.0 * rng.random((evaluations, 1, joints))
    phase = 2 * math.pi * rng.random((evaluations, 1, joints))
    tick_times = (np.arange(steps) // per_control * dt).reshape(1, steps, 1)
    return amplitude * (np.sin(frequency * (tick_times + dt) + phase) - np.sin(frequency * tick_times + phase)) / dt


def time_mujoco(mujoco, np, project, evaluations, physics_step):
    from mujoco import rollout

    model = mujoco.MjModel.from_xml_path(str(TWIN))
    model.opt.timestep = physics_step
    data = mujoco.MjData(model)
    scene = project["scene"]
    steps = round(sum(project["task"]["time_steps"]) / physics_step)
    controls = random_controls(np, evaluations, steps, model.nu, physics_step, scene["control_interval"])
    spec = mujoco.mjtState.mjSTATE_FULLPHYSICS
    initial = np.zeros((1, mujoco.mj_stateSize(model, spec)))
    mujoco.mj_getState(model, data, initial[0], spec)
    initial = np.repeat(initial, evaluations, axis=0)
    rollout.rollout(model, data, initial[:1], controls[:1])  # warm-up
    start = time.process_time()
    states, _ = rollout.rollout(model, data, initial, controls)
    cpu = time.process_time() - start
    again, _ = rollout.rollout(model, data, initial, controls)
    # The pelvis's height (the free joint's y) at the end, against its start height.
    height_index = 1 + 1  # full-physics state: time, then qpos (x, y, z of the root first)
    fallen = int(np.sum(states[:, -1, height_index] < 0.5 * initial[0, height_index]))
    return {"cpu_seconds": cpu, "evaluations_per_cpu_second": evaluations / cpu,
            "bit_identical_repeat": bool(np.array_equal(states, again)), "fallen": fallen,
            "finite": bool(np.all(np.isfinite(states)))}


def time_gac(gac, evaluations):
    out = subprocess.run([gac, "bench-sim", str(SAMPLE), "--evaluations", str(evaluations), "--threads", "1",
                          "--json"], check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--gac", default=str(ROOT / "build" / "bin" / "gac"))
    parser.add_argument("--evaluations", type=int, default=20)
    args = parser.parse_args()
    try:
        import mujoco
        import numpy as np
    except ImportError:
        print("skipped: the Python module mujoco is not installed (pip install mujoco)")
        return 0
    current, project = twin_is_current()
    if not current:
        print(f"{TWIN} is not what bench/humanoid_mjcf.py writes from the sample: regenerate it", file=sys.stderr)
        return 1
    scene = project["scene"]
    # MuJoCo at the project's step (the twin's), and at 1/240 s, the step every sample had
    # before the humanoid's went to 1/120 s: a ratio is only fair at equal steps, so both.
    steps = sorted({scene["physics_step"], REFERENCE_STEP})
    theirs = {step: time_mujoco(mujoco, np, project, args.evaluations, step) for step in steps}
    ours = time_gac(args.gac, args.evaluations)
    print(f"gac bench-sim at the project's step 1/{1 / scene['physics_step']:.0f} s, {scene['solver_iterations']} "
          f"solver iterations: {args.evaluations} evaluations, {1000 * ours['cpu_seconds'] / args.evaluations:.1f} ms "
          f"CPU each, {ours['evaluations_per_cpu_second']:.1f} evaluations per CPU second, {ours['blow_ups']} "
          f"blow-up(s)")
    for step, run in theirs.items():
        ratio = run["evaluations_per_cpu_second"] / ours["evaluations_per_cpu_second"]
        same = "the same step" if step == scene["physics_step"] else "MuJoCo at a finer step than gac"
        print(f"MuJoCo {mujoco.__version__} rollout at 1/{1 / step:.0f} s: {args.evaluations} evaluations, "
              f"{1000 * run['cpu_seconds'] / args.evaluations:.1f} ms CPU each, "
              f"{run['evaluations_per_cpu_second']:.1f} evaluations per CPU second "
              f"(bit-identical repeat: {run['bit_identical_repeat']}, fallen {run['fallen']}/{args.evaluations}, "
              f"finite: {run['finite']}); ratio (gac CPU time per evaluation / MuJoCo's): {ratio:.2f}x ({same})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
