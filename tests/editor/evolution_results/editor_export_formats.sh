# Export animation... in every format gac export writes: the dialog's format buttons (and
# the typed extension) pick it, GLB and the filmstrip are written at once, a GIF renders
# with the progress window, Cancel export leaves no file, the plot is the run's, and the
# dialog opens in the last export's folder, also in the next session.
source "$(dirname "$0")/results_lib.sh"
tiny_sample "$WORK/tiny.gac.json"
RUNS="$WORK/runs"
OUT="$WORK/exports"
CONFIG="$WORK/config"
mkdir -p "$OUT"
{ start_run_lines "$RUNS"; kept_animation_lines "$WORK/kept.gac.json"; cat <<SCRIPT
type $OUT/walk.glb
frames 1
click Export
frames 2
click Export animation...
frames 2
click Filmstrip
frames 1
click File name
type $OUT/strip.png
frames 1
click Export
frames 2
click Export animation...
frames 2
click Plot
frames 1
click File name
type $OUT/fitness.png
frames 1
click Export
frames 2
click Export animation...
frames 2
click MP4
frames 1
click File name
type $OUT/cancelled.mp4
frames 1
click Export
frames 3
screenshot $WORK/progress.png
click Cancel export
frames 2
click Export animation...
frames 2
click GIF
frames 1
click File name
type $OUT/walk.gif
frames 1
click Export
frames 60
SCRIPT
} >"$WORK/export.txt"
expect_success "$WORK/tiny.gac.json" --script "$WORK/export.txt" --config-dir "$CONFIG" --dump-state "$WORK/dump.json"
expect_true "$WORK/dump.json" '.error_message == ""'
expect_true "$WORK/dump.json" ".export_running == false and .export_folder == \"$OUT\""

# GLB by its extension: the binary glTF with a node per body of the 1dof sample.
[ "$(head -c 4 "$OUT/walk.glb")" = glTF ] || fail "walk.glb is not a GLB"
# The filmstrip: six frames of 320x400 side by side.
"$PROBE" "$OUT/strip.png" 0 0 1940 400 --not-blank >/dev/null || fail "strip.png is not a 1940x400 filmstrip"
# The plot of the run the panel works on: the best curve's blue in its fitness panel.
"$PROBE" "$OUT/fitness.png" 110 64 870 480 --colour 31 119 180 0 0.001 >/dev/null || fail "fitness.png has no best curve"
# The progress window showed while the MP4 rendered; Cancel left no file and no leftovers.
"$PROBE" "$WORK/progress.png" 0 0 1280 720 --not-blank >/dev/null || fail "no progress screenshot"
[ ! -e "$OUT/cancelled.mp4" ] || fail "the cancelled MP4 was written"
ls "$OUT" | grep -q 'tmp-' && fail "temporary files left: $(ls "$OUT")"
# The GIF: every frame of the 5-s animation at 50 fps (the playback rate 60 made whole hundredths).
if command -v ffprobe >/dev/null; then
  frames=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of default=nw=1:nk=1 "$OUT/walk.gif")
  [ "$frames" -gt 100 ] || fail "walk.gif has $frames frames"
fi

# The next session (the document keeps the animation, so it plays) opens the export
# dialog in the same folder. Export needs the animation: wait until it plays (a frame
# count ran out before its simulation did once frames got cheap).
printf 'wait_until playing timeout 60\nclick Run\nframes 2\nclick Export animation...\nframes 2\n' >"$WORK/reopen.txt"
expect_success "$WORK/kept.gac.json" --script "$WORK/reopen.txt" --config-dir "$CONFIG" --dump-state "$WORK/reopened.json"
expect_true "$WORK/reopened.json" ".export_folder == \"$OUT\" and .file_dialog_directory == \"$OUT\""
expect_true "$WORK/reopened.json" '.file_dialog_file_name == "animation.trajectory.json"'
echo "ok"
