#!/usr/bin/env bash
# Shared helpers of the editor's GUI tests. Each test is `bash TEST.sh EDITOR PROBE WORKDIR ...`
# (tests/CMakeLists.txt, gac_add_editor_gui_tests, passes SOURCE_DIR PNG_DIFF GAC as well).
set -euo pipefail
EDITOR="$1"
PROBE="$2"
WORK="$3"
rm -rf "$WORK"
mkdir -p "$WORK"

# Under the asan preset: Mesa's GL threads leave allocations LeakSanitizer cannot attribute
# (an "unknown module"), so leak checking is off for the editor; every other test keeps it.
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

# run_editor ARGS...: gac-editor under Xvfb at 1280x720; sets EXIT_CODE, keeps stderr in
# $WORK/stderr.txt and fails on the ImGui OpenGL backend's silent shader errors.
run_editor() {
  local attempt
  for attempt in 1 2 3; do
    EXIT_CODE=0
    # A random first display number: other test runs on this machine start Xvfb too.
    xvfb-run -a -n $((100 + RANDOM % 800)) -s "-screen 0 1280x720x24" "$EDITOR" "$@" 2>"$WORK/stderr.txt" ||
      EXIT_CODE=$?
    # xvfb-run sometimes fails to remove its temporary folder and then exits 5 instead of
    # the editor's code: run again, the editor's code is what the test is about.
    grep -q -e "Xvfb failed to start" -e "no display" -e "cannot open a window" \
      -e "xvfb-run: error: problem while cleaning up" "$WORK/stderr.txt" || break
  done
  cat "$WORK/stderr.txt" >&2
  if grep -q "ERROR: ImGui_ImplOpenGL3" "$WORK/stderr.txt"; then fail "the ImGui OpenGL3 backend reported an error"; fi
}

# expect_success ARGS...: run_editor, which must exit 0.
expect_success() {
  run_editor "$@"
  [ "$EXIT_CODE" -eq 0 ] || fail "gac-editor $* exited with $EXIT_CODE"
}

# dump_value DUMP KEY: the value of a top-level key of a --dump-state file (one line).
dump_value() {
  grep -m1 "^  \"$2\": " "$1" | sed -e "s/^  \"$2\": //" -e 's/,$//'
}

# expect_dump DUMP KEY VALUE
expect_dump() {
  local actual
  actual="$(dump_value "$1" "$2")"
  [ "$actual" = "$3" ] || fail "$2 is '$actual' in $1, expected '$3'"
}

# body_field DUMP BODY FIELD: a field of the named body in the dump's "bodies" list.
body_field() {
  awk -v body="\"name\": \"$2\"" -v field="\"$3\": " '
    index($0, body) { found = 1 }
    found && index($0, field) { sub(/^ *"[a-z_]+": /, ""); sub(/,$/, ""); print; exit }' "$1"
}

# body_screen DUMP BODY: "X Y" of the body's centre in the window, whole pixels.
body_screen() {
  body_field "$1" "$2" screen | tr -d '[],' | awk '{ printf "%d %d\n", $1, $2 }'
}

# probe PNG X0 Y0 X1 Y1 CHECKS...: png_probe, failing the test with its message.
probe() {
  "$PROBE" "$@" || fail "pixel check failed: $*"
}

# The repository (samples are copied from it; tests never write into it).
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)"

# json_value FILE JQ_FILTER: one value of a JSON file (strings without quotes).
json_value() {
  jq -r "$2" "$1"
}

# expect_json FILE JQ_FILTER VALUE
expect_json() {
  local actual
  actual="$(json_value "$1" "$2")"
  [ "$actual" = "$3" ] || fail "$2 is '$actual' in $1, expected '$3'"
}
