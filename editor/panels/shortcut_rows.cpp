#include "editor/panels/shortcut_rows.hpp"

namespace gac::editor {

std::span<const ShortcutRow> shortcutRows() {
  static const ShortcutRow kRows[] = {
      {"Orbit", "drag in the viewport (left or right button)"},
      {"Pan", "middle drag, or Shift + drag"},
      {"Zoom", "mouse wheel"},
      {"Camera", "arrows move on the ground, PgUp / PgDn raise and lower"},
      {"Frame selection", "F (the whole character when nothing is selected)"},
      {"Select", "click a body or a hinge's anchor dot; Ctrl+click adds a body; Esc clears"},
      {"Names", "point at a hinge (its dot or axis) or a body to see its name"},
      {"Gizmo", "W move, E rotate, R resize (a body on the ground keeps its bottom there); Ctrl snaps "
                "to 0.1 and 15 degrees while dragging"},
      {"Build", "Add box, Add sphere; select two bodies and Add hinge or Add fixed joint"},
      {"Undo / redo", "Ctrl+Z / Ctrl+Shift+Z or Ctrl+Y"},
      {"Duplicate / mirror", "Ctrl+D / Ctrl+M (Left/Right, L/R before or after the name swap sides)"},
      {"Delete", "Del (joints and goals that name a body go with it)"},
      {"Key-pose", "K adds one at the time cursor; Esc leaves pose editing"},
      {"Structure debug", "F5 starts it with every motor off (ragdoll), or switches ragdoll on and off"},
      {"  drive a joint", "1 / 2 the previous / next hinge (or click one in the outliner)"},
      {"  its motor", "3 / 4 faster / slower by 0.5 rad/s, 5 stops it"},
      {"  environment", "F4 saves the simulated state, F3 loads it as the new start"},
      {"Files", "Ctrl+N new, Ctrl+O open, Ctrl+S save, Ctrl+Shift+S save as, Ctrl+Q quit; drop a file "
                "or a thesis folder on the window to open it"},
  };
  return kRows;
}

}  // namespace gac::editor
