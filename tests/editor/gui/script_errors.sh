# Scripts that cannot run fail with exit code 3 and say why; no display fails with 1.
source "$(dirname "$0")/lib.sh"
echo "click No such button" >"$WORK/label.txt"
run_editor --script "$WORK/label.txt"
[ "$EXIT_CODE" -eq 3 ] || fail "a missing label gave exit code $EXIT_CODE, expected 3"
grep -q 'label.txt:1: no widget labelled "No such button"' "$WORK/stderr.txt" || fail "the message does not name the label"
printf 'frames 1\nfly to the moon\n' >"$WORK/unknown.txt"
run_editor --script "$WORK/unknown.txt"
[ "$EXIT_CODE" -eq 3 ] || fail "an unknown command gave exit code $EXIT_CODE, expected 3"
grep -q 'unknown.txt:2: fly: unknown command' "$WORK/stderr.txt" || fail "the message does not name the line"
echo "wait_until generation 2 timeout 5" >"$WORK/wait.txt"
run_editor --script "$WORK/wait.txt"
[ "$EXIT_CODE" -eq 3 ] || fail "waiting without an evolution gave exit code $EXIT_CODE, expected 3"
grep -q 'no evolution running' "$WORK/stderr.txt" || fail "the wait failure does not say why"
code=0
env -u DISPLAY "$EDITOR" --frames 1 2>"$WORK/nodisplay.txt" || code=$?
[ "$code" -eq 1 ] || fail "no display gave exit code $code, expected 1"
grep -q "no display" "$WORK/nodisplay.txt" || fail "no display: the message does not say so"
echo "ok"
