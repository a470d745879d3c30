# An evolution started in the editor writes the run directory `gac evolve` writes: after
# Stop, `gac replay` reproduces its best bit for bit and `gac evolve --resume` continues it.
source "$(dirname "$0")/results_lib.sh"
tiny_sample "$WORK/tiny.gac.json"
RUNS="$WORK/runs"
{ start_run_lines "$RUNS"; cat <<SCRIPT
click Stop
frames 2
screenshot $WORK/stopped.png
SCRIPT
} >"$WORK/evolve.txt"
expect_success "$WORK/tiny.gac.json" --script "$WORK/evolve.txt" --dump-state "$WORK/dump.json"
expect_true "$WORK/dump.json" '.generation >= 2'
RUN="$(json_value "$WORK/dump.json" .run_directory)"
[ "$(dirname "$RUN")" = "$RUNS" ] || fail "the run directory $RUN is not in the Runs folder $RUNS"
for file in project.gac.json generation log.csv best.genome.json summary.json; do
  [ -s "$RUN/$file" ] || fail "the editor's run directory has no $file"
done
# The files describe the last generation the editor saw (or the one it finished on exit).
generations="$(jq -r .generations "$RUN/summary.json")"
[ "$generations" -ge "$(json_value "$WORK/dump.json" .generation)" ] || fail "summary.json is behind the editor"
[ "$(jq -r .interrupted "$RUN/summary.json")" = "true" ] || fail "a stopped run is not marked interrupted"
[ "$(($(wc -l <"$RUN/log.csv") - 1))" -eq "$generations" ] || fail "log.csv has not one line per generation"
expect_gac replay "$RUN" --json
[ "$(jq -r .matches_summary "$WORK/gac.out")" = "true" ] || fail "gac replay differs: $(cat "$WORK/gac.out")"
expect_gac evolve "$RUN/project.gac.json" --out "$RUN" --resume --generations $((generations + 1)) --quiet
[ "$(jq -r .generations "$RUN/summary.json")" -eq $((generations + 1)) ] || fail "--resume did not add a generation"
expect_gac replay "$RUN"
echo "ok"
