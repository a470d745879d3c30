#pragma once
// Everything the editor knows: the open document, selection, undo history, camera,
// which panels are shown, and what the background jobs report. One instance, owned by
// the application loop, passed to every panel.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/model/project.hpp"
#include "core/util/diagnostics.hpp"
#include "editor/app/frame_pacing.hpp"
#include "editor/selection.hpp"
#include "editor/undo_stack.hpp"
#include "editor/viewport/camera.hpp"
#include "editor/viewport/gizmo_math.hpp"
#include "editor/viewport/viewport_drag.hpp"

namespace gac::editor {

class AnimationExportJob;
class EvolutionWorkspace;
class StructureDebugSession;

/// What the evolution back end reports to the UI (filled by updateEvolution every frame).
struct EvolutionStatusView {
  bool running = false;
  bool paused = false;  // the run waits at a generation's end (Pause took effect)
  int generation = 0;
  std::optional<double> best_fitness;
  int document_serial = 0;  // EditorState::document_serial the evolution last followed
  double timeline_synced = -1.0;  // the timeline time the playback last set (< 0: not watching)
  bool animation_playing = false;  // the viewport plays an animation whose recording is ready
};

/// The file browser dialog: what it is choosing a path for.
struct FileDialogState {
  enum class Purpose { Open, SaveAs, ImportFolder, OpenRun, ExportAnimation };
  Purpose purpose = Purpose::Open;
  bool requested = false;      // open it on the next frame
  std::string directory;       // the folder being listed
  std::string file_name;       // typed or picked name
  std::string replace_path;    // Save As onto this existing file waits for "Replace?"
  int export_choice = 0;       // Export animation: index into animationExportChoices()
};

/// What to do once the unsaved-changes prompt is answered with Save or Discard.
struct PendingDocumentAction {
  enum class Kind { None, Quit, New, Open } kind = Kind::None;
  std::string path;            // Open: the file to open
};

/// Where the user's per-machine files go (recent files, autosaves of untitled documents).
struct UserPaths {
  std::string config_dir;  // empty: nothing is persisted (scripted runs without --config-dir)
};

/// A recovery file (autosave) newer than the document just opened, offered by a prompt.
struct RecoveryOffer {
  std::string path;        // the recovery file; empty: nothing is offered
  bool requested = false;  // open the prompt on the next frame
};

/// The resizable panels' sizes this frame (window pixels); imgui.ini keeps them.
struct PanelSizes {
  float outliner_width = 0.0f;
  float right_width = 0.0f;      // the inspector or the evolution panel
  float timeline_height = 0.0f;
};

/// Where the viewport drew the gizmo this frame (window pixels), for scripts that drag it.
struct GizmoScreen {
  bool shown = false;
  Vec3 origin;      // x, y (z unused)
  Vec3 handles[3];  // the tip of the x, y and z handle (move, resize), or a ring point (rotate)
};

/// What is under the pointer in the viewport this frame (its name is shown there).
struct ViewportHover {
  enum class Kind { None, Body, Hinge };
  Kind kind = Kind::None;
  std::size_t index = 0;  // body or hinge
};

/// Where the viewport drew the facing arrow (window pixels; both zero when not drawn).
struct ScreenSegment {
  Vec3 from, to;  // x, y (z unused)
};

struct EditorState {
  // --- the document ---
  Project project;
  std::string document_path;  // empty while untitled
  int document_serial = 0;    // counts replaceDocument (New/Open), so that others notice a new document
  Diagnostics diagnostics;    // validation of `project`, refreshed after every edit

  // --- what the user works on ---
  Selection selection;
  PoseRef active_pose;            // the key-pose (or final pose) being edited, if any
  std::string active_pose_body;   // the body whose target in the active pose is selected
  GizmoMode gizmo_mode = GizmoMode::Move;
  double timeline_time = 0.0;     // seconds
  OrbitCamera camera;
  PixelRect viewport_rect;        // where the 3-D view is this frame (window pixels)
  ViewportDrag viewport_drag;     // a drag in the viewport in progress (defers the undo entry)
  bool snap = false;              // gizmo drags snap (0.1 units, 15 degrees); Ctrl toggles while dragging
  GizmoScreen gizmo_screen;       // filled by the viewport
  ViewportHover viewport_hover;   // filled by the viewport
  ScreenSegment facing_arrow_screen;  // filled by the viewport
  bool resize_about_centre = false;  // resizing keeps the centre; otherwise a body on the ground keeps its bottom there

  // --- panels ---
  bool show_toolbar = true;
  bool show_outliner = true;
  bool show_inspector = true;
  bool show_timeline = true;
  bool show_status_bar = true;
  bool show_grid = true;
  bool show_joints = true;
  bool show_goals = true;
  bool show_com = true;
  bool show_evolution = false;   // the Evolution panel (added on top of this shell)
  bool show_about = false;

  // --- application ---
  UserPaths user_paths;
  PixelRect window_rect{0, 0, 0, 0};  // the window on the screen (screen pixels); zero when headless
  bool scripted = false;          // driven by --script/--frames: no ini, fixed time step
  int evolving_frame_rate = kDefaultEvolvingFrameRate;  // frames per second while an evolution runs (0: no cap)
  std::vector<std::string> recent_files;  // most recent first
  std::string export_folder;              // where Export animation... opens (the last export's folder)
  std::string runs_folder;  // where this document's runs go, as the user chose it ("": beside it; runs_folder.hpp)
  std::string runs_folder_field;  // the Run tab's Runs folder text as it is being typed
  std::shared_ptr<AnimationExportJob> export_job;  // a video export in progress
  std::string status_message;
  double status_message_time = 0.0;  // seconds of application time it was set at
  std::string error_message;         // shown in a modal until dismissed
  bool quit_confirmed = false;       // the loop ends
  FileDialogState file_dialog;
  PendingDocumentAction pending_action;  // waits for the unsaved-changes prompt
  bool unsaved_prompt_requested = false;
  double time_seconds = 0.0;         // application time (fixed step when scripted)
  double last_autosave_time = 0.0;
  double autosave_interval = 120.0;  // seconds between autosaves of a dirty document
  RecoveryOffer recovery;
  PanelSizes panel_sizes;
  EvolutionStatusView evolution;
  std::shared_ptr<EvolutionWorkspace> evolution_workspace;  // the run and its playback (editor/evolution/)
  std::shared_ptr<StructureDebugSession> debug;  // structure debug running (thesis appendix B)

  // --- documents and undo ---
  /// Replaces the document (New/Open): clears history and selection, marks it saved.
  void replaceDocument(Project document, std::string path);
  /// Names the edit in progress; it becomes one undo entry when the frame ends.
  void noteEdit(std::string label);
  /// Ends a frame: turns the changes since the last entry into one undo entry, unless a
  /// drag (`interaction_active`) is still going on. Refreshes validation after a change.
  void commitPendingEdit(bool interaction_active);
  void undo();
  void redo();
  bool canUndo() const { return undo_stack_.canUndo() || changedSinceCommit(); }
  bool canRedo() const { return undo_stack_.canRedo(); }
  const UndoStack& undoStack() const { return undo_stack_; }
  /// The document differs from what was last opened or saved.
  bool dirty() const { return dirty_; }
  /// Records that the document was written to `path` as it is now.
  void markSaved(std::string path);
  /// Re-runs validation on the current document.
  void revalidate();
  /// Shows `message` in the status bar for a few seconds.
  void setStatus(std::string message);

 private:
  bool changedSinceCommit() const;
  /// Makes `restored` (from the undo history) the document, keeping the camera view.
  void restoreFromHistory(Project restored);
  UndoStack undo_stack_;
  Project committed_;  // the document as of the newest undo entry
  Project saved_;      // the document as of the last open/save
  std::string pending_label_;
  bool dirty_ = false;
};

/// Whether two documents differ in content (the camera view does not count).
bool sameDocumentContent(const Project& a, const Project& b);

}  // namespace gac::editor
