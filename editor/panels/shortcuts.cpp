// Keyboard shortcuts. ImGui 1.86 indexes keys by the platform's codes (GLFW here).

#include <GLFW/glfw3.h>
#include <imgui.h>

#include "editor/debug/debug_actions.hpp"
#include "editor/debug/structure_debug.hpp"
#include "editor/editor_actions.hpp"
#include "editor/files/document_files.hpp"
#include "editor/panels/panels.hpp"

namespace gac::editor {

namespace {
constexpr double kCameraStep = 0.5;  // units per arrow key press
bool pressed(int key) { return ImGui::IsKeyPressed(key, true); }
}  // namespace

void handleShortcuts(EditorState& state) {
  ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput) return;
  bool ctrl = io.KeyCtrl, shift = io.KeyShift;
  if (ctrl) {
    if (pressed(GLFW_KEY_Z) && !shift) state.undo();
    else if ((pressed(GLFW_KEY_Z) && shift) || pressed(GLFW_KEY_Y)) state.redo();
    else if (pressed(GLFW_KEY_S) && shift) openFileDialog(state, FileDialogState::Purpose::SaveAs);
    else if (pressed(GLFW_KEY_S)) saveOrAskForPath(state);
    else if (pressed(GLFW_KEY_O)) openFileDialog(state, FileDialogState::Purpose::Open);
    else if (pressed(GLFW_KEY_N)) requestDocumentAction(state, {PendingDocumentAction::Kind::New, ""});
    else if (pressed(GLFW_KEY_Q)) requestDocumentAction(state, {PendingDocumentAction::Kind::Quit, ""});
    else if (pressed(GLFW_KEY_D)) duplicateSelectionAction(state);
    else if (pressed(GLFW_KEY_M)) mirrorSelectionAction(state);
    return;
  }
  // Structure debug (thesis appendix B): F5 ragdoll, 1/2 joint, 3/4/5 velocity, F4/F3 save/load.
  if (pressed(GLFW_KEY_F5)) ragdollAction(state);
  if (state.debug) {
    StructureDebugSession& debug = *state.debug;
    // The selection follows the driven joint, so the outliner shows it too.
    if (pressed(GLFW_KEY_1) || pressed(GLFW_KEY_2)) {
      debug.selectJoint(pressed(GLFW_KEY_1) ? -1 : 1);
      if (!debug.currentJointName().empty()) state.selection.selectHinge(static_cast<std::size_t>(debug.currentJoint()));
    }
    if (pressed(GLFW_KEY_3)) debug.changeVelocity(StructureDebugSession::kVelocityStep);
    if (pressed(GLFW_KEY_4)) debug.changeVelocity(-StructureDebugSession::kVelocityStep);
    if (pressed(GLFW_KEY_5)) debug.zeroVelocity();
    if (pressed(GLFW_KEY_F4)) saveEnvironmentAction(state);
    if (pressed(GLFW_KEY_F3)) loadEnvironmentAction(state);
  }
  if (pressed(GLFW_KEY_DELETE)) deleteSelectionAction(state);
  if (pressed(GLFW_KEY_F)) frameSelectionAction(state);
  if (pressed(GLFW_KEY_W)) state.gizmo_mode = GizmoMode::Move;
  if (pressed(GLFW_KEY_E)) state.gizmo_mode = GizmoMode::Rotate;
  if (pressed(GLFW_KEY_R)) state.gizmo_mode = GizmoMode::Resize;
  if (pressed(GLFW_KEY_K)) addKeyPoseAction(state);
  if (pressed(GLFW_KEY_ESCAPE)) {
    if (state.active_pose.active()) selectPoseAction(state, {});
    else state.selection.clear();
  }
  // The thesis' camera keys (appendix B): arrows move, PgUp/PgDn raise and lower.
  if (pressed(GLFW_KEY_UP)) state.camera.moveOnGround(kCameraStep, 0.0);
  if (pressed(GLFW_KEY_DOWN)) state.camera.moveOnGround(-kCameraStep, 0.0);
  if (pressed(GLFW_KEY_LEFT)) state.camera.moveOnGround(0.0, -kCameraStep);
  if (pressed(GLFW_KEY_RIGHT)) state.camera.moveOnGround(0.0, kCameraStep);
  if (pressed(GLFW_KEY_PAGE_UP)) state.camera.target.y += kCameraStep;
  if (pressed(GLFW_KEY_PAGE_DOWN)) state.camera.target.y -= kCameraStep;
}

}  // namespace gac::editor
