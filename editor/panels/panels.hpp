#pragma once
// The editor's panels, each a free function drawing one part of the window from the
// EditorState. Layout (editor_layout.cpp) places them around the viewport.

#include "editor/editor_state.hpp"

namespace gac::editor {

/// The whole editor: menu bar, toolbar, outliner, inspector, timeline, status bar,
/// viewport and modal dialogs. Fills state.viewport_rect for the renderer.
void drawEditor(EditorState& state);

void drawMenuBar(EditorState& state);
void drawToolbarPanel(EditorState& state);
void drawOutlinerPanel(EditorState& state);
void drawInspectorPanel(EditorState& state);
void drawTimelinePanel(EditorState& state);
/// Evolution: settings, Start/Pause/Resume/Stop, live plots, population, gene tweaking.
void drawEvolutionPanel(EditorState& state);
void drawStatusBar(EditorState& state);
/// The 3-D view's input (camera, picking, gizmo, goal dragging) and its 2-D overlays.
void drawViewportPanel(EditorState& state);
/// Structure debug's panel (in the right column while a session runs): state, driven
/// joint, hinge angles, keys.
void drawStructureDebugPanel(EditorState& state);
/// Modal dialogs: file browser, unsaved-changes prompt, error messages, about.
void drawDialogs(EditorState& state);
/// Keyboard shortcuts that work anywhere outside text fields.
void handleShortcuts(EditorState& state);

}  // namespace gac::editor
