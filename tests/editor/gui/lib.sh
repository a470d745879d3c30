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

# body_field DUMP BODY FIELD: a field of the named body in the dump's "bodies" list, as
# compact JSON ("[0,0.5,0]").
body_field() {
  jq -c --arg body "$2" --arg field "$3" '.bodies[] | select(.name == $body) | .[$field]' "$1"
}

# body_screen DUMP BODY: "X Y" of the body's centre in the window, whole pixels.
body_screen() {
  jq -r --arg body "$2" '.bodies[] | select(.name == $body) | .screen | "\(.[0] | floor) \(.[1] | floor)"' "$1"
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

# expect_json FILE JQ_FILTER VALUE: the filter yields VALUE.
expect_json() {
  local actual
  actual="$(json_value "$1" "$2")"
  [ "$actual" = "$3" ] || fail "$2 is '$actual' in $1, expected '$3'"
}

# expect_true FILE JQ_FILTER: the filter yields true.
expect_true() {
  [ "$(jq -r "$2" "$1")" = "true" ] || fail "$2 is not true in $1: $(jq -c "$2" "$1" 2>&1 | head -c 300)"
}

# two_body_hinge_lines: script lines that build a box and a sphere joined by a hinge (the
# start of most scripts).
two_body_hinge_lines() {
  printf '%s\n' "click Add box" "click Add sphere" "click Box1" "ctrl+click Sphere1" "click Add hinge"
}

# final_pose_scene DUMP: the two-body character with its final pose open for editing, built
# by $WORK/build.txt (the start of scripts that drag Sphere1), its state dumped to DUMP; sets
# sx sy to Sphere1 on the screen.
final_pose_scene() {
  { two_body_hinge_lines; printf '%s\n' "click Final pose" "frames 1"; } >"$WORK/build.txt"
  expect_success --script "$WORK/build.txt" --dump-state "$1"
  read -r sx sy <<<"$(body_screen "$1" Sphere1)"
}

# sample_documents: ORIGINAL (the 1dof sample), OTHER (the 3dof sample), BODIES (the
# original's body count) and DOC, a copy of the original in $WORK to open and change.
sample_documents() {
  ORIGINAL="$REPO/samples/1dof/1dof.gac.json"
  OTHER="$REPO/samples/3dof/3dof.gac.json"
  BODIES="$(jq '.structure.bodies | length' "$ORIGINAL")"
  DOC="$WORK/doc.gac.json"
  cp "$ORIGINAL" "$DOC"
}

# interactive XDOTOOL_ACTIONS ARGS...: a person's session (no --script/--frames) under
# Xvfb, driven by xdotool in window coordinates, ended with Ctrl+Q. It runs in $WORK/cwd with
# XDG_CONFIG_HOME=$WORK/xdg and HOME=$WORK/home (which the test creates).
interactive() {
  local actions="$1"
  shift
  local attempt
  for attempt in 1 2 3; do
    EXIT_CODE=0
    xvfb-run -a -n $((100 + RANDOM % 800)) -s "-screen 0 1280x720x24" bash -c '
      work="$1" editor="$2" actions="$3"; shift 3
      cd "$work/cwd"
      XDG_CONFIG_HOME="$work/xdg" HOME="$work/home" timeout 60 "$editor" "$@" &
      pid=$!
      wid="$(timeout 30 xdotool search --sync --onlyvisible --name "GAC Editor" | head -1)"
      [ -n "$wid" ] || { echo "the editor window did not appear" >&2; kill $pid; exit 1; }
      sleep 1
      for step in $actions; do
        case "$step" in
          move:*) xy="${step#move:}"; xdotool mousemove --window "$wid" "${xy%,*}" "${xy#*,}" ;;
          down) xdotool mousedown 1 ;;
          up) xdotool mouseup 1 ;;
        esac
        sleep 0.3
      done
      # Held like a person would: ImGui 1.86 misses a press and release within one frame.
      xdotool mousemove --window "$wid" 640 400 sleep 0.3 keydown ctrl sleep 0.3 keydown q sleep 0.3 keyup q keyup ctrl
      wait $pid' _ "$WORK" "$EDITOR" "$actions" "$@" 2>"$WORK/stderr.txt" || EXIT_CODE=$?
    grep -q -e "Xvfb failed to start" -e "xvfb-run: error: problem while cleaning up" "$WORK/stderr.txt" || break
  done
  cat "$WORK/stderr.txt" >&2
  [ "$EXIT_CODE" -eq 0 ] || fail "the interactive session exited with $EXIT_CODE"
}
