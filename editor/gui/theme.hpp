#pragma once
// The editor's look: a dark theme with a blue accent and a readable sans-serif font.

namespace gac::editor {

/// Loads the UI font (DejaVu Sans if installed, else ImGui's own, scaled) at
/// `pixel_size` and styles every widget. Call once after ImGui::CreateContext.
void applyEditorTheme(float pixel_size);

}  // namespace gac::editor
