#!/usr/bin/env bash
# End-to-end checks of `gac export`:
#   check_export.sh GAC_BINARY CASE WORK_DIR SAMPLES_DIR [PNG_PROBE] [TOOLS_DIR]
# TOOLS_DIR holds gltf_validate.js and blender_check.py. Exit 77 (ctest SKIP) when an
# outside client a case needs (node and gltf-validator, Blender, ffprobe) is missing.
set -u
gac=$1
case_name=$2
work=$3
samples=$4
png_probe=${5:-}
tools=${6:-}
validate_js=$tools/gltf_validate.js
mkdir -p "$work"
rm -rf "${work:?}"/*
fail() { echo "FAIL: $*"; exit 1; }
skip() { echo "SKIP: $*"; exit 77; }
# Offscreen rendering (filmstrip, video) goes through Mesa, whose EGL driver leaves
# allocations LeakSanitizer reports from an unloaded module: leak checks off for those, as
# for the editor's GUI scripts (tests/editor/gui/lib.sh).
case "$case_name" in
  filmstrip|video) export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" ;;
esac

# A genome of `count` genes in [0,1], the same on every run.
genome() { awk -v n="$1" -v s="$2" 'BEGIN { srand(s); printf "{\"genome\": ["; for (i = 0; i < n; i++) printf "%s%.6f", (i ? ", " : ""), rand(); print "]}" }'; }
genome_length() { "$gac" info "$1" --json | sed -n 's/.*"genome_length": \([0-9]*\).*/\1/p'; }
no_temporaries() { ! ls "$work"/*.tmp-* >/dev/null 2>&1 || fail "temporary file left behind: $(ls "$work"/*.tmp-*)"; }
# ffprobe's value of one stream field.
probe() { ffprobe -v error -count_frames -select_streams v:0 -show_entries "stream=$2" -of default=nw=1:nk=1 "$1"; }

seven="$samples/7dof"
genome "$(genome_length "$seven")" 7 >"$work/seven.genome.json"

case $case_name in
  formats)
    # csv: a header and one row per frame (5 s at 60 fps and t = 0), every angle and pose.
    "$gac" export "$seven" --genome "$work/seven.genome.json" --format csv --out "$work/walk.csv" >"$work/out.txt" \
      || fail "csv exit $?"
    grep -q "^wrote $work/walk.csv: csv, 301 frames at 60 fps" "$work/out.txt" || fail "report: $(cat "$work/out.txt")"
    [[ $(wc -l <"$work/walk.csv") == 302 ]] || fail "csv lines: $(wc -l <"$work/walk.csv")"
    header=$(head -1 "$work/walk.csv")
    [[ $header == time,abdomen_pitch_deg,* ]] || fail "csv header: ${header:0:80}"
    # 1 time + 7 hinges + 8 bodies x 7 + 3 COM columns in every row.
    awk -F, '{ if (NF != 67) { print "row " NR " has " NF " columns"; exit 1 } }' "$work/walk.csv" || fail "csv columns"
    grep -q ",pelvis_x,pelvis_y,pelvis_z,pelvis_qx,pelvis_qy,pelvis_qz,pelvis_qw," <<<"$header" || fail "pose columns"
    # --unit-scale multiplies positions: pelvis_y at t = 0 is 4.71, 471 in centimetres.
    "$gac" export "$seven" --genome "$work/seven.genome.json" --out "$work/cm.csv" --unit-scale 100 --quiet || fail "scaled"
    column=$(head -1 "$work/cm.csv" | tr , '\n' | grep -n '^pelvis_y$' | cut -d: -f1)
    y=$(sed -n 2p "$work/cm.csv" | cut -d, -f"$column")
    awk -v y="$y" 'BEGIN { exit !(y > 470.9 && y < 471.1) }' || fail "scaled pelvis_y $y"

    # gltf: nodes for 8 bodies and the ground, 16 channels, 301 keyframes; --no-ground drops it.
    "$gac" export "$seven" --genome "$work/seven.genome.json" --format gltf --out "$work/walk.gltf" --quiet \
      || fail "gltf exit $?"
    [[ $(jq -r .asset.version "$work/walk.gltf") == 2.0 ]] || fail "gltf version"
    [[ $(jq '.nodes | length' "$work/walk.gltf") == 9 ]] || fail "gltf nodes: $(jq '.nodes | length' "$work/walk.gltf")"
    [[ $(jq -r '.nodes[8].name' "$work/walk.gltf") == ground ]] || fail "no ground node"
    [[ $(jq '.animations[0].channels | length' "$work/walk.gltf") == 16 ]] || fail "gltf channels"
    input=$(jq '.animations[0].samplers[0].input' "$work/walk.gltf")
    [[ $(jq ".accessors[$input].count" "$work/walk.gltf") == 301 ]] || fail "gltf keyframes"
    [[ $(jq ".accessors[$input].max[0]" "$work/walk.gltf") == 5 ]] || fail "gltf last time"
    [[ $(jq -r '.nodes[] | select(.name == "left_shank") | .extras.gac.parent_joint.name' "$work/walk.gltf") == left_knee_pitch ]] \
      || fail "joint extras"
    "$gac" export "$seven" --genome "$work/seven.genome.json" --out "$work/bare.gltf" --no-ground --quiet || fail "no ground"
    [[ $(jq '.nodes | length' "$work/bare.gltf") == 8 ]] || fail "--no-ground nodes"

    # glb: the binary container (magic, version 2, its length), by extension.
    "$gac" export "$seven" --genome "$work/seven.genome.json" --out "$work/walk.glb" --quiet || fail "glb exit $?"
    [[ $(head -c 4 "$work/walk.glb") == glTF ]] || fail "glb magic"
    [[ $(od -An -tu4 -j4 -N4 "$work/walk.glb" | tr -d ' ') == 2 ]] || fail "glb version"
    [[ $(od -An -tu4 -j8 -N4 "$work/walk.glb" | tr -d ' ') == $(stat -c %s "$work/walk.glb") ]] || fail "glb length"

    # bvh: one root with 6 channels, 7 hinge joints with 3, 301 frames of 6 + 7 x 3 values.
    "$gac" export "$seven" --genome "$work/seven.genome.json" --format bvh --out "$work/walk.bvh" --quiet || fail "bvh exit $?"
    [[ $(head -1 "$work/walk.bvh") == HIERARCHY ]] || fail "bvh header"
    [[ $(grep -c '^ROOT ' "$work/walk.bvh") == 1 ]] || fail "bvh roots"
    [[ $(grep -c 'JOINT ' "$work/walk.bvh") == 7 ]] || fail "bvh joints: $(grep -c 'JOINT ' "$work/walk.bvh")"
    [[ $(grep -c 'CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation' "$work/walk.bvh") == 1 ]] || fail "root channels"
    grep -q '^Frames: 301$' "$work/walk.bvh" || fail "bvh frames"
    grep -q '^Frame Time: 0.01666666667$' "$work/walk.bvh" || fail "bvh frame time"
    awk '/^Frame Time/ { motion = 1; next } motion { if (NF != 27) { print "frame line " NR " has " NF " values"; exit 1 } }' \
      "$work/walk.bvh" || fail "bvh values per frame"
    # --fps and --seconds: 2 s at 30 fps.
    "$gac" export "$seven" --genome "$work/seven.genome.json" --out "$work/short.bvh" --fps 30 --seconds 2 --quiet || fail "fps"
    grep -q '^Frames: 61$' "$work/short.bvh" || fail "2 s at 30 fps: $(grep Frames "$work/short.bvh")"
    no_temporaries
    ;;
  gltf-validator)
    # Khronos glTF-Validator: 0 errors and 0 warnings on every sample's .gltf and .glb.
    command -v node >/dev/null || skip "node is not installed"
    [[ -n $tools ]] || fail "no tools folder given"
    node "$validate_js" /dev/null >/dev/null 2>&1
    [[ $? == 77 ]] && skip "$(node "$validate_js" /dev/null)"
    for sample in "$samples"/*/; do
      name=$(basename "$sample")
      genome "$(genome_length "$sample")" 3 >"$work/$name.genome.json"
      for format in gltf glb; do
        "$gac" export "$sample" --genome "$work/$name.genome.json" --out "$work/$name.$format" --fps 30 --quiet \
          || fail "$name $format exit $?"
        report=$(node "$validate_js" "$work/$name.$format") || fail "$name.$format: $report"
        echo "$name.$format: $report"
      done
    done
    ;;
  run-directory)
    # A run directory exports its best genome (project.gac.json + best.genome.json).
    "$gac" evolve "$samples/1dof" --out "$work/run" --generations 1 --population 4 --threads 1 --quiet >/dev/null \
      || fail "evolve exit $?"
    "$gac" export "$work/run" --out "$work/best.csv" >"$work/out.txt" || fail "export exit $?"
    grep -q "from $work/run/best.genome.json" "$work/out.txt" || fail "report: $(cat "$work/out.txt")"
    "$gac" export "$work/run" --out "$work/best.bvh" --quiet || fail "bvh exit $?"
    grep -q '^Frames: 301$' "$work/best.bvh" || fail "bvh frames"
    # The same genome from the project gives the same file.
    "$gac" export "$samples/1dof" --genome "$work/run/best.genome.json" --out "$work/same.csv" --quiet || fail "project"
    cmp -s "$work/best.csv" "$work/same.csv" || fail "run directory and project differ"
    ;;
  bad-input)
    err=$("$gac" export "$work/nowhere" --out "$work/x.csv" 2>&1 >/dev/null); code=$?
    [[ $code == 1 ]] || fail "missing source exit $code"
    grep -q "nowhere:0: no such run directory or project" <<<"$err" || fail "message: $err"
    err=$("$gac" export "$seven" --genome "$work/seven.genome.json" --format webm --out "$work/x.webm" 2>&1 >/dev/null); code=$?
    [[ $code == 1 ]] || fail "unknown format exit $code"
    grep -q 'unknown format "webm"; use one of csv, gltf, glb, bvh, mp4, gif, filmstrip, plot' <<<"$err" || fail "message: $err"
    err=$("$gac" export "$seven" --genome "$work/seven.genome.json" --out "$work/x.dat" 2>&1 >/dev/null); code=$?
    [[ $code == 1 ]] || fail "no format exit $code"
    grep -q 'cannot tell the format from' <<<"$err" || fail "message: $err"
    err=$("$gac" export "$seven" --genome "$work/seven.genome.json" --out "$work/missing/x.csv" 2>&1 >/dev/null); code=$?
    [[ $code == 1 ]] || fail "missing folder exit $code"
    grep -q "the folder $work/missing does not exist" <<<"$err" || fail "message: $err"
    err=$("$gac" export "$seven" --genome "$work/seven.genome.json" --out /proc/gac-export.csv 2>&1 >/dev/null); code=$?
    [[ $code == 1 ]] || fail "unwritable exit $code"
    grep -q "/proc/gac-export.csv" <<<"$err" || fail "message: $err"
    err=$("$gac" export "$seven" --genome "$work/seven.genome.json" --out "$work" --format csv 2>&1 >/dev/null); code=$?
    [[ $code == 1 ]] || fail "folder as out exit $code"
    grep -q "is a folder" <<<"$err" || fail "message: $err"
    err=$("$gac" export "$seven" --out "$work/x.csv" 2>&1 >/dev/null); code=$?
    [[ $code == 1 ]] || fail "no genome exit $code"
    grep -q "pass --genome FILE or a run directory" <<<"$err" || fail "message: $err"
    err=$("$gac" export "$seven" --genome "$work/seven.genome.json" --out "$work/x.csv" --fps -3 2>&1 >/dev/null); code=$?
    [[ $code == 1 ]] || fail "bad fps exit $code"
    grep -q -- "--fps must be in (0, 1000]" <<<"$err" || fail "message: $err"
    err=$("$gac" export "$seven" --genome "$work/seven.genome.json" --out "$work/x.png" --format plot 2>&1 >/dev/null); code=$?
    [[ $code == 1 ]] || fail "plot of a project exit $code"
    grep -q "a plot needs a run directory" <<<"$err" || fail "message: $err"
    # A failed export leaves the file it would have replaced as it was, and no temporary file.
    "$gac" export "$seven" --genome "$work/seven.genome.json" --out "$work/keep.csv" --quiet || fail "first export"
    cp "$work/keep.csv" "$work/before.csv"
    echo '[0.5]' >"$work/short.json"
    err=$("$gac" export "$seven" --genome "$work/short.json" --out "$work/keep.csv" 2>&1 >/dev/null); code=$?
    [[ $code == 1 ]] || fail "short genome exit $code"
    grep -q "short.json:0: /genome: has 1 genes; the project needs $(genome_length "$seven") (" <<<"$err" || fail "message: $err"
    cmp -s "$work/keep.csv" "$work/before.csv" || fail "a failed export changed the file"
    ls "$work"/x.* >/dev/null 2>&1 && fail "a failed export wrote $(ls "$work"/x.*)"
    no_temporaries
    ;;
  blender)
    # Blender imports our glTF (one object per body, actions over the clip) and BVH (one bone
    # per joint) and puts the bodies where the CSV of the same animation has them.
    command -v blender >/dev/null || skip "Blender is not installed (opt-in: scripts/install-deps --clients)"
    [[ -n $tools ]] || fail "no tools folder given"
    for name in 1dof 7dof-ball-kick 15dof-humanoid quadruped-8dof; do
      sample="$samples/$name"
      genome "$(genome_length "$sample")" 5 >"$work/$name.genome.json"
      for format in gltf bvh csv; do
        "$gac" export "$sample" --genome "$work/$name.genome.json" --out "$work/$name.$format" --fps 30 --seconds 2 --quiet \
          || fail "$name $format exit $?"
      done
      blender -b --factory-startup --python "$tools/blender_check.py" -- "$work/$name.gltf" "$work/$name.bvh" \
        "$work/$name.csv" 30 >"$work/$name.blender.txt" 2>&1 || fail "$name: $(grep -E 'FAIL|Error' "$work/$name.blender.txt" | head -5)"
      echo "$name: $(grep -E '^(glTF|BVH):' "$work/$name.blender.txt" | tr '\n' ' ')"
    done
    ;;
  plot)
    [[ -n $png_probe ]] || skip "png_probe is not built (GAC_BUILD_EDITOR=OFF)"
    "$gac" evolve "$samples/1dof" --out "$work/run" --generations 3 --population 4 --threads 1 --quiet >/dev/null \
      || fail "evolve exit $?"
    "$gac" export "$work/run" --format plot --out "$work/plot.png" >"$work/out.txt" || fail "plot exit $?"
    grep -q "^wrote $work/plot.png: plot of 3 generations, 900x540$" "$work/out.txt" || fail "report: $(cat "$work/out.txt")"
    # The data area (110..870 x 50..480): the best curve's blue and the mean's orange in it,
    # the y axis black down its left edge, tick labels left of it.
    "$png_probe" "$work/plot.png" 110 50 870 480 --colour 31 119 180 0 0.002 >/dev/null || fail "no best curve"
    "$png_probe" "$work/plot.png" 110 50 870 480 --colour 255 127 14 0 0.002 >/dev/null || fail "no mean curve"
    "$png_probe" "$work/plot.png" 109 60 111 470 --colour 0 0 0 0 0.95 >/dev/null || fail "no y axis"
    "$png_probe" "$work/plot.png" 40 50 100 480 --colour 0 0 0 0 0.003 >/dev/null || fail "no y tick labels"
    "$png_probe" "$work/plot.png" 110 482 870 540 --colour 0 0 0 0 0.01 >/dev/null || fail "no x ticks and label"
    "$png_probe" "$work/plot.png" 110 50 870 480 --absent 44 160 44 0 >/dev/null || fail "mutation curve without --plot-genes"
    # --plot-genes: a mutation-probability panel (green) and a genes panel (red best genome).
    "$gac" export "$work/run" --format plot --plot-genes --out "$work/genes.png" --quiet || fail "genes exit $?"
    "$png_probe" "$work/genes.png" 110 560 870 760 --colour 44 160 44 0 0.002 >/dev/null || fail "no mutation curve"
    "$png_probe" "$work/genes.png" 110 760 870 1080 --colour 214 39 40 0 0.0002 >/dev/null || fail "no best genes"
    no_temporaries
    ;;
  filmstrip)
    [[ -n $png_probe ]] || skip "png_probe is not built (GAC_BUILD_EDITOR=OFF)"
    "$gac" export "$seven" --genome "$work/seven.genome.json" --format filmstrip --frames 4 --size 200x250 \
      --out "$work/strip.png" --quiet || fail "filmstrip exit $?"
    out=$("$png_probe" "$work/strip.png" 0 0 812 250) || fail "not 812x250: $out"  # 4 x 200 + 3 gaps of 4
    for tile in 0 1 2 3; do
      left=$((tile * 204))
      # Each frame: the character (not the sky's or the ground's flat colours) in the middle,
      # a white time label at the top left.
      "$png_probe" "$work/strip.png" $((left + 60)) 60 $((left + 140)) 200 --not-blank >/dev/null || fail "tile $tile blank"
      "$png_probe" "$work/strip.png" $((left + 8)) 8 $((left + 120)) 22 --colour 255 255 255 0 0.05 >/dev/null \
        || fail "tile $tile has no time label"
      if ((tile > 0)); then
        "$png_probe" "$work/strip.png" $((left - 4)) 0 "$left" 250 --colour 40 40 44 0 1 >/dev/null || fail "gap $tile"
      fi
    done
    # The torso's blue (0.25, 0.45, 0.8), lit, somewhere in the first frame.
    "$png_probe" "$work/strip.png" 0 0 200 250 --colour 64 115 204 60 0.005 >/dev/null || fail "no torso colour"
    no_temporaries
    ;;
  video)
    command -v ffprobe >/dev/null || skip "ffprobe is not installed"
    "$gac" export "$seven" --genome "$work/seven.genome.json" --out "$work/walk.mp4" --seconds 2 --size 320x240 \
      >"$work/out.txt" 2>"$work/err.txt" || fail "mp4 exit $?: $(cat "$work/err.txt")"
    [[ $(probe "$work/walk.mp4" codec_name) == h264 ]] || fail "mp4 codec $(probe "$work/walk.mp4" codec_name)"
    [[ $(probe "$work/walk.mp4" pix_fmt) == yuv420p ]] || fail "mp4 pixel format"
    [[ $(probe "$work/walk.mp4" width)x$(probe "$work/walk.mp4" height) == 320x240 ]] || fail "mp4 size"
    [[ $(probe "$work/walk.mp4" nb_read_frames) == 121 ]] || fail "mp4 frames $(probe "$work/walk.mp4" nb_read_frames)"
    [[ $(probe "$work/walk.mp4" r_frame_rate) == 60/1 ]] || fail "mp4 rate $(probe "$work/walk.mp4" r_frame_rate)"
    grep -q "rendered 121/121 frames" "$work/err.txt" || fail "progress lines: $(cat "$work/err.txt")"
    # GIF: without --fps the playback rate 60 becomes 50 (GIF delays are whole hundredths).
    "$gac" export "$seven" --genome "$work/seven.genome.json" --out "$work/walk.gif" --seconds 1 --size 160x120 --quiet \
      || fail "gif exit $?"
    [[ $(probe "$work/walk.gif" codec_name) == gif ]] || fail "gif codec"
    [[ $(probe "$work/walk.gif" width)x$(probe "$work/walk.gif" height) == 160x120 ]] || fail "gif size"
    [[ $(probe "$work/walk.gif" nb_read_frames) == 51 ]] || fail "gif frames $(probe "$work/walk.gif" nb_read_frames)"
    # On a terminal the progress is a bar redrawn in place on stderr.
    if command -v script >/dev/null; then
      script -qec "'$gac' export '$seven' --genome '$work/seven.genome.json' --out '$work/tty.mp4' --seconds 0.5 --size 64x48" \
        /dev/null >"$work/tty.txt" 2>&1 || fail "export on a terminal: $(cat "$work/tty.txt")"
      grep -q '\[##############################\] 31/31 frames' "$work/tty.txt" || fail "no progress bar: $(cat -v "$work/tty.txt")"
    fi
    # Problems: an odd size for H.264, ffmpeg missing, ffmpeg failing; no file, no leftovers.
    err=$("$gac" export "$seven" --genome "$work/seven.genome.json" --out "$work/odd.mp4" --size 321x240 2>&1 >/dev/null); code=$?
    [[ $code == 1 ]] || fail "odd size exit $code"
    grep -q "needs an even width and height" <<<"$err" || fail "message: $err"
    err=$("$gac" export "$seven" --genome "$work/seven.genome.json" --out "$work/none.mp4" --ffmpeg /nonexistent/ffmpeg 2>&1 >/dev/null); code=$?
    [[ $code == 1 ]] || fail "missing ffmpeg exit $code"
    grep -q 'ffmpeg ("/nonexistent/ffmpeg") was not found' <<<"$err" || fail "message: $err"
    err=$("$gac" export "$seven" --genome "$work/seven.genome.json" --out "$work/false.mp4" --size 64x48 --ffmpeg /bin/false 2>&1 >/dev/null); code=$?
    [[ $code == 1 ]] || fail "failing ffmpeg exit $code"
    grep -q "ffmpeg failed" <<<"$err" || fail "message: $err"
    ls "$work"/odd.mp4 "$work"/none.mp4 "$work"/false.mp4 >/dev/null 2>&1 && fail "a failed export wrote a file"
    no_temporaries
    ;;
  *) fail "unknown case $case_name" ;;
esac
echo "PASS: $case_name"
