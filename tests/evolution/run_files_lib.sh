# Helpers the run-directory tests source: the parts of a run's files that must agree
# bit for bit between two runs of the same seed (timings and thread counts left out), and
# waiting for a run in the background to get somewhere.

# Value of a top-level number member of our own pretty-printed JSON (one member per line).
json_number() { sed -n "s/^  \"$2\": \([^,]*\),\{0,1\}$/\1/p" "$1"; }

# summary.json without the members that depend on the machine's speed or the thread count.
stable_summary() { grep -v -E '"(wall_seconds|evaluations_per_second|threads|interrupted)"' "$1"; }

# The generation file without wall-clock seconds.
stable_generation() { grep -v -E '"seconds"' "$1"; }

# log.csv without its last column (seconds).
stable_log() { sed 's/,[^,]*$//' "$1"; }
# A CMA-ES log.csv without its seconds column (the 8th, before sigma and restart).
stable_cmaes_log() { cut -d, -f1-7,9- "$1"; }

# wait_for TRIES COMMAND...: runs COMMAND every 0.05 s until it succeeds, at most TRIES times;
# fails if it never did.
wait_for() {
  local tries=$1
  shift
  for _ in $(seq 1 "$tries"); do
    "$@" && return 0
    sleep 0.05
  done
  return 1
}

# generation_reached FILE N: the generation file FILE exists and holds generation N to 9 (N a digit).
generation_reached() { [ -f "$1" ] && grep -q "\"generation\": [$2-9]" "$1"; }
