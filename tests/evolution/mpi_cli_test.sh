#!/usr/bin/env bash
# End-to-end tests of `mpirun -np N gac evolve ... --mpi` on localhost (docs/mpi.md): the
# same bits as one process whatever the rank and thread counts, a killed rank ends the run
# with a message, and --resume (with or without MPI) continues it bit for bit.
# Usage: mpi_cli_test.sh CASE GAC SAMPLE_DIR. Exit 77 (skipped) without mpirun.
set -euo pipefail
case_name="$1"
gac="$(realpath "$2")"
sample="$3"

if ! command -v mpirun >/dev/null; then
  echo "SKIP: mpirun not found (scripts/install-deps installs openmpi-bin)"
  exit 77
fi
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

fail() { echo "FAIL: $*" >&2; exit 1; }

source "$(dirname "$0")/run_files_lib.sh"

# CI runs as root, which mpirun refuses unless told otherwise.
if [ "$(id -u)" = 0 ]; then export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; fi
# More ranks than cores, threads free to move between them.
mpi_run() {
  local ranks="$1"
  shift
  timeout 100 mpirun --oversubscribe --bind-to none -np "$ranks" "$@"
}

# The two runs in $1 and $2 are the same bit for bit (timings and thread counts aside).
same_run() {
  local log_filter="$3"
  diff <(stable_summary "$1/summary.json") <(stable_summary "$2/summary.json") || fail "$2: summary differs from $1"
  diff <(stable_generation "$1/generation") <(stable_generation "$2/generation") ||
    fail "$2: final population differs from $1"
  diff <("$log_filter" "$1/log.csv") <("$log_filter" "$2/log.csv") || fail "$2: log.csv differs from $1"
  cmp "$1/best.genome.json" "$2/best.genome.json" || fail "$2: best genome differs from $1"
}

# The pid of rank $2 of the job mpirun $1 started (a child of mpirun on localhost).
rank_pid() {
  local child
  for child in $(pgrep -P "$1"); do
    if tr '\0' '\n' <"/proc/$child/environ" 2>/dev/null | grep -qx "OMPI_COMM_WORLD_RANK=$2"; then
      echo "$child"
      return
    fi
  done
}

ga=(--seed 3 --population 24 --generations 6 --quiet)
cmaes=(--optimiser cmaes --seed 4 --population 8 --generations 6 --quiet)

case "$case_name" in
  ga-agrees)
    # One process on 2 threads, then 2 ranks x 1 thread and 3 ranks x 2 threads.
    "$gac" evolve "$sample" --out "$work/alone" --threads 2 "${ga[@]}"
    mpi_run 2 "$gac" evolve "$sample" --out "$work/np2" --threads 1 --mpi "${ga[@]}"
    mpi_run 3 "$gac" evolve "$sample" --out "$work/np3" --threads 2 --mpi --seed 3 --population 24 --generations 6 \
      >"$work/np3.out" 2>/dev/null
    same_run "$work/alone" "$work/np2" stable_log
    same_run "$work/alone" "$work/np3" stable_log
    [ "$(json_number "$work/np2/summary.json" threads)" = 2 ] || fail "2 ranks x 1 thread: summary.json threads"
    [ "$(json_number "$work/np3/summary.json" threads)" = 6 ] || fail "3 ranks x 2 threads: summary.json threads"
    grep -q "on 6 threads in 3 MPI processes" "$work/np3.out" || fail "no MPI line: $(cat "$work/np3.out")"
    "$gac" replay "$work/np3" >/dev/null || fail "replay of the MPI run differs"
    ;;

  cmaes-agrees)
    "$gac" evolve "$sample" --out "$work/alone" --threads 1 "${cmaes[@]}"
    mpi_run 3 "$gac" evolve "$sample" --out "$work/np3" --threads 1 --mpi "${cmaes[@]}"
    same_run "$work/alone" "$work/np3" stable_cmaes_log
    grep -q '"optimiser": "cmaes"' "$work/np3/generation" || fail "not a CMA-ES run"
    ;;

  kill-resume)
    # Rank 2 of 3 is killed mid-run: the job ends (no hang) with mpirun's message and ours,
    # the run directory keeps its last whole generation, and --resume with MPI and without
    # it both end where the unbroken run ends.
    long=(--seed 5 --population 30 --generations 10 --threads 1)
    "$gac" evolve "$sample" --out "$work/unbroken" --quiet "${long[@]}"
    mpirun --oversubscribe --bind-to none -np 3 "$gac" evolve "$sample" --out "$work/killed" --mpi "${long[@]}" >"$work/killed.out" 2>"$work/killed.err" &
    mpirun_pid=$!
    wait_for 1200 generation_reached "$work/killed/generation" 3 || true
    victim=$(rank_pid "$mpirun_pid" 2)
    [ -n "$victim" ] || fail "rank 2 not found (did the run end before it could be killed?)"
    kill -9 "$victim"
    for _ in $(seq 1 600); do
      kill -0 "$mpirun_pid" 2>/dev/null || break
      sleep 0.1
    done
    if kill -0 "$mpirun_pid" 2>/dev/null; then
      kill -9 "$mpirun_pid"
      fail "the job still runs 60 s after rank 2 was killed"
    fi
    status=0
    wait "$mpirun_pid" || status=$?
    [ "$status" != 0 ] || fail "the job with a killed rank exited 0"
    grep -q "rank 2 with PID .* exited on signal 9" "$work/killed.err" || fail "mpirun does not name rank 2: $(cat "$work/killed.err")"
    grep -q "gac evolve: mpirun ended the job" "$work/killed.err" || fail "no message from gac: $(cat "$work/killed.err")"
    [ ! -f "$work/killed/summary.json" ] || fail "the killed run wrote a summary"
    generation=$(json_number "$work/killed/generation" generation)
    [ "$generation" -ge 3 ] && [ "$generation" -lt 10 ] || fail "killed at generation $generation"
    cp -r "$work/killed" "$work/killed-plain"
    mpi_run 2 "$gac" evolve "$sample" --out "$work/killed" --resume --mpi --threads 1 --quiet
    "$gac" evolve "$sample" --out "$work/killed-plain" --resume --threads 2 --quiet
    same_run "$work/unbroken" "$work/killed" stable_log
    same_run "$work/unbroken" "$work/killed-plain" stable_log
    echo "killed after generation $generation; what it said:"
    cat "$work/killed.err"
    ;;

  bad-input)
    # Rank 0's refusals end the whole job with exit code 1 and the usual message.
    status=0
    mpi_run 2 "$gac" evolve "$work/missing.gac.json" --out "$work/run" --mpi 2>"$work/err" || status=$?
    [ "$status" = 1 ] || fail "missing project under mpirun: exit code $status, not 1"
    grep -q "missing.gac.json" "$work/err" || fail "the message does not name the file: $(cat "$work/err")"
    mpi_run 2 "$gac" evolve "$sample" --out "$work/run" --mpi --population 6 --generations 1 --quiet
    status=0
    mpi_run 2 "$gac" evolve "$sample" --out "$work/run" --mpi --quiet 2>"$work/err" || status=$?
    [ "$status" = 1 ] || fail "an existing run directory under mpirun: exit code $status, not 1"
    grep -q "already holds a run" "$work/err" || fail "no message about the existing run: $(cat "$work/err")"
    ;;

  *) fail "unknown case $case_name" ;;
esac
echo "ok: $case_name"
