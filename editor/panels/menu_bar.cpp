// The main menu bar: File, Edit, Add, View, Debug, Help.

#include <imgui.h>

#include <filesystem>

#include "editor/debug/debug_actions.hpp"
#include "editor/debug/structure_debug.hpp"
#include "editor/editor_actions.hpp"
#include "editor/files/document_files.hpp"
#include "editor/files/recent_files.hpp"
#include "editor/gui/widgets.hpp"
#include "editor/panels/panels.hpp"

namespace gac::editor {

namespace {

/// A View menu entry that shows or hides something (scripts click it by its label).
void toggleItem(const char* label, bool& shown) {
  if (gui::menuItem(label, nullptr, shown)) shown = !shown;
}

/// One item per recent file: its name, its folder on the right. Scripts can click it by
/// the name or by the full path.
void drawRecentFilesMenu(EditorState& state) {
  std::string chosen;
  for (std::size_t i = 0; i < state.recent_files.size(); ++i) {
    const std::string& path = state.recent_files[i];
    std::error_code error;
    std::filesystem::path file(path);
    std::string folder = file.parent_path().string() + (std::filesystem::exists(file, error) ? "" : "  (missing)");
    std::string label = file.filename().string() + "##recent" + std::to_string(i);
    if (gui::menuItem(label.c_str(), folder.c_str())) chosen = path;
    gui::recordLastItem(path.c_str());
  }
  ImGui::Separator();
  if (gui::menuItem("Clear recent files")) clearRecentFiles(state);
  if (!chosen.empty()) openRecentFile(state, chosen);  // after the loop: it may change the list
}

void drawFileMenu(EditorState& state) {
  if (!gui::beginMenu("File")) return;
  if (gui::menuItem("New", "Ctrl+N")) requestDocumentAction(state, {PendingDocumentAction::Kind::New, ""});
  if (gui::menuItem("Open...", "Ctrl+O")) openFileDialog(state, FileDialogState::Purpose::Open);
  if (gui::beginMenu("Open Recent", !state.recent_files.empty())) {
    drawRecentFilesMenu(state);
    ImGui::EndMenu();
  }
  if (gui::menuItem("Import thesis folder...")) openFileDialog(state, FileDialogState::Purpose::ImportFolder);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("A folder with Structure.xml, Phenotype.xml and Application_inputs.xml: the original GAC's files");
  ImGui::Separator();
  if (gui::menuItem("Save", "Ctrl+S")) saveOrAskForPath(state);
  if (gui::menuItem("Save As...", "Ctrl+Shift+S")) openFileDialog(state, FileDialogState::Purpose::SaveAs);
  ImGui::Separator();
  if (gui::menuItem("Quit", "Ctrl+Q")) requestDocumentAction(state, {PendingDocumentAction::Kind::Quit, ""});
  ImGui::EndMenu();
}

void drawEditMenu(EditorState& state) {
  if (!gui::beginMenu("Edit")) return;
  std::string undo = "Undo " + state.undoStack().undoLabel();
  std::string redo = "Redo " + state.undoStack().redoLabel();
  if (gui::menuItem((undo + "###Undo").c_str(), "Ctrl+Z", false, state.canUndo())) state.undo();
  if (gui::menuItem((redo + "###Redo").c_str(), "Ctrl+Shift+Z", false, state.canRedo())) state.redo();
  ImGui::Separator();
  bool bodies = state.selection.kind == SelectionKind::Bodies;
  if (gui::menuItem("Duplicate", "Ctrl+D", false, bodies)) duplicateSelectionAction(state);
  if (gui::menuItem("Mirror left/right", "Ctrl+M", false, bodies)) mirrorSelectionAction(state);
  if (gui::menuItem("Delete", "Del", false, state.selection.kind != SelectionKind::None)) deleteSelectionAction(state);
  ImGui::EndMenu();
}

void drawAddMenu(EditorState& state) {
  if (!gui::beginMenu("Add")) return;
  if (gui::menuItem("Add box")) addBodyAction(state, BodyShape::Box);
  if (gui::menuItem("Add sphere")) addBodyAction(state, BodyShape::Sphere);
  ImGui::Separator();
  if (gui::menuItem("Add hinge")) addHingeAction(state);
  if (gui::menuItem("Add fixed joint")) addFixedJointAction(state);
  ImGui::Separator();
  if (gui::menuItem("Add key-pose")) addKeyPoseAction(state);
  ImGui::EndMenu();
}

void drawViewMenu(EditorState& state) {
  if (!gui::beginMenu("View")) return;
  toggleItem("Toolbar", state.show_toolbar);
  toggleItem("Outliner", state.show_outliner);
  toggleItem("Inspector", state.show_inspector);
  toggleItem("Timeline", state.show_timeline);
  toggleItem("Status bar", state.show_status_bar);
  toggleItem("Evolution panel", state.show_evolution);
  ImGui::Separator();
  toggleItem("Grid", state.show_grid);
  toggleItem("Joints", state.show_joints);
  toggleItem("Goals", state.show_goals);
  toggleItem("Centre of mass", state.show_com);
  ImGui::Separator();
  if (gui::menuItem("Frame selection", "F")) frameSelectionAction(state);
  ImGui::EndMenu();
}

void drawDebugMenu(EditorState& state) {
  if (!gui::beginMenu("Debug")) return;
  if (gui::menuItem("Structure debug", nullptr, state.debug != nullptr)) toggleStructureDebugAction(state);
  if (gui::menuItem("Ragdoll", "F5", state.debug && state.debug->ragdoll())) ragdollAction(state);
  bool running = state.debug != nullptr;
  if (gui::menuItem("Reset simulation", nullptr, false, running)) state.debug->reset();
  if (gui::menuItem("Save environment", "F4", false, running)) saveEnvironmentAction(state);
  if (gui::menuItem("Load environment", "F3", false, running)) loadEnvironmentAction(state);
  ImGui::EndMenu();
}

void drawHelpMenu(EditorState& state) {
  if (!gui::beginMenu("Help")) return;
  if (gui::menuItem("Keyboard shortcuts and about")) state.show_about = true;
  ImGui::EndMenu();
}

}  // namespace

void drawMenuBar(EditorState& state) {
  if (!ImGui::BeginMainMenuBar()) return;
  drawFileMenu(state);
  drawEditMenu(state);
  drawAddMenu(state);
  drawViewMenu(state);
  drawDebugMenu(state);
  drawHelpMenu(state);
  ImGui::EndMainMenuBar();
}

}  // namespace gac::editor
