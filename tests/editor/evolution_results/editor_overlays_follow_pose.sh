# While the viewport plays an animation, the overlays are drawn at the pose shown, not at the
# document pose: a character placed 3 m up falls to the ground in its kept animation; held
# at t = 3 s, the COM marker is on the fallen bodies and no longer where the document has it.
source "$(dirname "$0")/results_lib.sh"
tiny_sample "$WORK/tiny.gac.json"
jq '.structure.bodies |= map(.position[1] += 3) | .structure.hinges |= map(.anchor[1] += 3)
    | .evolution.animation_genome = [0.5, 0.5, 0.5]' "$WORK/tiny.gac.json" >"$WORK/floating.gac.json"
cat >"$WORK/hold.txt" <<SCRIPT
frames 5
click Play
ctrl+click Time
key ctrl+a
type 3
key enter
frames 4
screenshot $WORK/held.png
SCRIPT
expect_success "$WORK/floating.gac.json" --script "$WORK/hold.txt" --dump-state "$WORK/held.json"
expect_true "$WORK/held.json" '.shown_individual == "loaded" and (.playback_time - 3 | fabs) < 0.01'
# Expected screen positions of the COM (mass-weighted, close enough on screen for bodies this
# near each other): at the shown bodies, and at the document's.
com() { # DUMP LIST: "X Y" of the masses (rear 1, front 0.5) weighted over LIST's screen positions
  jq -r "[.$2[] | .screen] as \$s | [(\$s[0][0] * 1 + \$s[1][0] * 0.5) / 1.5, (\$s[0][1] * 1 + \$s[1][1] * 0.5) / 1.5]
         | map(floor) | join(\" \")" "$1"
}
read -r shown_x shown_y <<<"$(com "$WORK/held.json" shown_bodies)"
read -r doc_x doc_y <<<"$(com "$WORK/held.json" bodies)"
# The character flails on the ground after landing, so its COM at 3 s sits 0.8-0.9 units up
# (80-82 px below the document's, 3.41 units up): any drop of 50 px is a fall.
[ $((doc_y - shown_y)) -lt -50 ] || fail "the bodies did not fall on screen (COM at $doc_x,$doc_y -> $shown_x,$shown_y)"
# The marker: white quadrants inside a dark disc (radius 7 px).
probe "$WORK/held.png" $((shown_x - 8)) $((shown_y - 8)) $((shown_x + 8)) $((shown_y + 8)) --colour 255 255 255 40 0.08
if "$PROBE" "$WORK/held.png" $((doc_x - 8)) $((doc_y - 8)) $((doc_x + 8)) $((doc_y + 8)) --colour 255 255 255 40 0.08 \
  >/dev/null 2>&1; then
  fail "a COM marker is still drawn at the document pose ($doc_x,$doc_y)"
fi
# The hinge follows too: its yellow axis is near the fallen bodies, none is left up at the document pose.
probe "$WORK/held.png" $((shown_x - 60)) $((shown_y - 40)) $((shown_x + 60)) $((shown_y + 20)) --colour 250 205 70 30 0.004
if "$PROBE" "$WORK/held.png" $((doc_x - 60)) $((doc_y - 40)) $((doc_x + 60)) $((doc_y + 20)) --colour 250 205 70 30 0.004 \
  >/dev/null 2>&1; then
  fail "a hinge axis is still drawn at the document pose"
fi
echo "ok"
