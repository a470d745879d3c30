# Helpers of the evolution-results GUI tests, on top of the Evolution panel's helpers.
# Each test is `bash TEST.sh EDITOR PROBE WORKDIR SOURCE_DIR PNG_DIFF GAC`.
source "$(dirname "${BASH_SOURCE[0]}")/../evolution_gui/evolution_lib.sh"
GAC="$6"

# expect_gac ARGS...: the gac CLI, which must exit 0 (its output in $WORK/gac.out).
expect_gac() {
  "$GAC" "$@" >"$WORK/gac.out" 2>"$WORK/gac.err" || fail "gac $* exited with $?: $(cat "$WORK/gac.err")"
}
