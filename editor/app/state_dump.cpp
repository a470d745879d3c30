#include "editor/app/state_dump.hpp"

#include <cmath>

#include "editor/app/json_writer.hpp"
#include "editor/edit/pose_targets.hpp"
#include "editor/evolution/evolution_hooks.hpp"
#include "editor/debug/structure_debug.hpp"
#include "editor/script/widget_registry.hpp"

namespace gac::editor {

namespace {

void writeCounts(JsonWriter& json, const EditorState& state) {
  const Structure& structure = state.project.structure;
  json.value("body_count", structure.bodies.size());
  json.value("joint_count", structure.hinges.size() + structure.fixed_joints.size());
  json.value("hinge_count", structure.hinges.size());
  json.value("fixed_joint_count", structure.fixed_joints.size());
  json.value("key_pose_count", state.project.task.key_poses.size());
  json.value("position_goal_count", state.project.task.body_position_goals.size());
}

void writeEvolution(JsonWriter& json, const EditorState& state) {
  json.value("generation", state.evolution.generation);
  json.value("best_fitness", state.evolution.best_fitness);
  json.value("evolution_running", state.evolution.running);
  writeEvolutionDump(json, state);
}

void writeSelection(JsonWriter& json, const EditorState& state) {
  const Structure& structure = state.project.structure;
  const Selection& selection = state.selection;
  json.beginArray("selected");
  switch (selection.kind) {
    case SelectionKind::Bodies:
      for (std::size_t index : selection.bodies) json.value(nullptr, structure.bodies[index].name);
      break;
    case SelectionKind::Hinge: json.value(nullptr, structure.hinges[selection.joint].name); break;
    case SelectionKind::FixedJoint: json.value(nullptr, structure.fixed_joints[selection.joint].name); break;
    case SelectionKind::None: break;
  }
  json.endArray();
  const char* kinds[] = {"none", "bodies", "hinge", "fixed_joint"};
  json.value("selected_kind", kinds[static_cast<int>(selection.kind)]);
  const char* pose = state.active_pose.kind == PoseRef::Kind::Final     ? "final"
                     : state.active_pose.kind == PoseRef::Kind::KeyPose ? "key_pose"
                                                                        : "none";
  json.value("active_pose", pose);
  if (state.active_pose.kind == PoseRef::Kind::KeyPose) json.value("active_key_pose", state.active_pose.index);
}

void writeHistory(JsonWriter& json, const EditorState& state) {
  json.value("dirty", state.dirty());
  json.value("undo_count", state.undoStack().undoCount());
  json.value("redo_count", state.undoStack().redoCount());
  json.value("document_path", state.document_path);
  json.value("status_message", state.status_message);
  json.value("problem_count", state.diagnostics.items().size());
  json.beginArray("problems");  // "ELEMENT: message" ("warning: " before a warning's message)
  for (const Diagnostic& problem : state.diagnostics.items())
    json.value(nullptr, problem.where.element + ": " + (problem.severity == Severity::Warning ? "warning: " : "") +
                            problem.message);
  json.endArray();
}

/// The file side: history, messages, the recovery offer, the layout and whether the user quit.
void writeFiles(JsonWriter& json, const EditorState& state) {
  json.beginArray("recent_files");
  for (const std::string& path : state.recent_files) json.value(nullptr, path);
  json.endArray();
  json.value("error_message", state.error_message);
  json.value("export_folder", state.export_folder);
  json.value("export_running", state.export_job != nullptr);
  json.value("file_dialog_directory", state.file_dialog.directory);
  json.value("file_dialog_file_name", state.file_dialog.file_name);
  json.value("recovery_offered", state.recovery.path);
  json.value("quit_requested", state.quit_confirmed);
  json.beginObject("layout");
  json.value("outliner_width", static_cast<double>(state.panel_sizes.outliner_width));
  json.value("right_panel_width", static_cast<double>(state.panel_sizes.right_width));
  json.value("timeline_height", static_cast<double>(state.panel_sizes.timeline_height));
  // The window on the screen (zero when headless), which [GAC][Session] in imgui.ini keeps.
  json.value("window_x", state.window_rect.x);
  json.value("window_y", state.window_rect.y);
  json.value("window_width", state.window_rect.width);
  json.value("window_height", state.window_rect.height);
  json.value("show_outliner", state.show_outliner);
  json.value("show_timeline", state.show_timeline);
  json.value("show_evolution", state.show_evolution);
  json.endObject();
}

/// Where a world point is in the window (pixels) under `key` ("screen" unless told), so scripts
/// can click or drag it; null when the camera cannot project it.
void writeScreenPosition(JsonWriter& json, const EditorState& state, Vec3 point, const char* key = "screen") {
  double x = 0, y = 0;
  if (state.camera.project(state.viewport_rect, point, x, y)) json.value(key, Vec3{x, y, 0.0});
  else json.null(key);
}

/// Which axes a goal or target uses, as 1 (used) or 0 per axis.
Vec3 usedAxes(AxisFlags use) { return Vec3{use.x ? 1.0 : 0.0, use.y ? 1.0 : 0.0, use.z ? 1.0 : 0.0}; }

void writeStructure(JsonWriter& json, const EditorState& state) {
  const Structure& structure = state.project.structure;
  json.beginArray("bodies");
  for (const Body& body : structure.bodies) {
    json.beginObject();
    json.value("name", body.name);
    json.value("shape", body.shape == BodyShape::Box ? "box" : "sphere");
    json.value("position", body.position);
    json.value("orientation_angle_deg", body.orientation.angle_deg);
    json.value("orientation_axis", body.orientation.axis);
    json.value("half_extents", body.half_extents);
    json.value("radius", body.radius);
    json.value("mass", body.mass);
    json.value("colour", Vec3{body.colour.r, body.colour.g, body.colour.b});
    writeScreenPosition(json, state, body.position);
    json.endObject();
  }
  json.endArray();
  json.beginArray("hinges");
  for (const HingeJoint& hinge : structure.hinges) {
    json.beginObject();
    json.value("name", hinge.name);
    json.value("body0", hinge.body0);
    json.value("body1", hinge.body1);
    json.value("anchor", hinge.anchor);
    json.value("axis", hinge.axis);
    json.value("limit_low_deg", hinge.limit_low_deg);
    json.value("limit_high_deg", hinge.limit_high_deg);
    writeScreenPosition(json, state, hinge.anchor);
    // The tip of the axis' positive end (where its arrowhead is), on screen.
    const double length =
        std::sqrt(hinge.axis.x * hinge.axis.x + hinge.axis.y * hinge.axis.y + hinge.axis.z * hinge.axis.z);
    const double reach = length > 0 ? 0.53 / length : 0.0;
    const Vec3 tip{hinge.anchor.x + hinge.axis.x * reach, hinge.anchor.y + hinge.axis.y * reach, hinge.anchor.z + hinge.axis.z * reach};
    writeScreenPosition(json, state, tip, "positive_screen");
    json.endObject();
  }
  json.endArray();
  json.beginArray("fixed_joints");
  for (const FixedJoint& joint : structure.fixed_joints) {
    json.beginObject();
    json.value("name", joint.name);
    json.value("body0", joint.body0);
    json.value("body1", joint.body1);
    json.endObject();
  }
  json.endArray();
}

void writeGoals(JsonWriter& json, const EditorState& state) {
  const Task& task = state.project.task;
  json.value("duration", task.duration());
  json.beginArray("position_goals");
  Project project = state.project;  // findPoseTarget hands out pointers into a project
  for (const PositionGoal& goal : task.body_position_goals) {
    json.beginObject();
    json.value("body", goal.body);
    // Where the viewport draws the goal's target (window pixels), to check overlays against.
    auto target = findPoseTarget(project, PoseRef{PoseRef::Kind::Final, 0}, goal.body);
    if (target) writeScreenPosition(json, state, targetWorldPosition(project, *target));
    else json.null("screen");
    json.value("absolute", goal.absolute);
    json.value("target", goal.target);
    json.value("tolerance", goal.tolerance);
    json.value("use", usedAxes(goal.use));
    json.endObject();
  }
  json.endArray();
  json.beginArray("key_poses");
  for (const KeyPose& pose : task.key_poses) {
    json.beginObject();
    json.value("time", pose.time);
    json.beginArray("targets");
    for (const KeyPoseTarget& target : pose.targets) {
      json.beginObject();
      json.value("body", target.body);
      json.value("absolute", target.absolute);
      json.value("position", target.position);
      json.value("tolerance", target.tolerance);
      json.value("use", usedAxes(target.use));
      json.endObject();
    }
    json.endArray();
    json.endObject();
  }
  json.endArray();
}

void writeStructureDebug(JsonWriter& json, const EditorState& state) {
  json.beginObject("structure_debug");
  json.value("running", state.debug != nullptr);
  if (state.debug) {
    json.value("ragdoll", state.debug->ragdoll());
    json.value("time", state.debug->time());
    json.value("joint", state.debug->currentJointName());
    json.value("motor_velocity", state.debug->currentVelocity());
    json.beginArray("joint_angles_rad");
    for (double angle : state.debug->jointAngles()) json.value(nullptr, angle);
    json.endArray();
    json.beginArray("body_positions");
    for (const BodyPlacement& placement : state.debug->placements()) json.value(nullptr, placement.position);
    json.endArray();
  }
  json.endObject();
}

/// Where the gizmo is on screen, so that scripts can drag its handles.
void writeGizmo(JsonWriter& json, const EditorState& state) {
  const char* modes[] = {"move", "rotate", "resize"};
  json.beginObject("gizmo");
  json.value("shown", state.gizmo_screen.shown);
  json.value("mode", modes[static_cast<int>(state.gizmo_mode)]);
  json.value("origin", state.gizmo_screen.origin);
  json.beginArray("handles");
  for (const Vec3& handle : state.gizmo_screen.handles) json.value(nullptr, handle);
  json.endArray();
  json.endObject();
}

/// What the pointer is over in the viewport, and where the facing arrow is drawn.
void writeViewportOverlays(JsonWriter& json, const EditorState& state) {
  const Structure& structure = state.project.structure;
  json.beginObject("viewport_hover");
  const ViewportHover& hover = state.viewport_hover;
  const bool body = hover.kind == ViewportHover::Kind::Body && hover.index < structure.bodies.size();
  const bool hinge = hover.kind == ViewportHover::Kind::Hinge && hover.index < structure.hinges.size();
  json.value("kind", body ? "body" : hinge ? "hinge" : "none");
  json.value("name", body ? structure.bodies[hover.index].name : hinge ? structure.hinges[hover.index].name : "");
  json.endObject();
  json.beginObject("facing_arrow");
  json.value("from", state.facing_arrow_screen.from);
  json.value("to", state.facing_arrow_screen.to);
  json.endObject();
}

void writeCamera(JsonWriter& json, const OrbitCamera& camera) {
  json.beginObject("camera");
  json.value("target", camera.target);
  json.value("distance", camera.distance);
  json.value("yaw_deg", camera.yaw_deg);
  json.value("pitch_deg", camera.pitch_deg);
  json.endObject();
}

}  // namespace

/// Where scripts can click: every labelled widget of the last frame.
void writeWidgets(JsonWriter& json, const WidgetRegistry& widgets) {
  json.beginObject("widgets");
  for (const auto& [label, rect] : widgets.drawn()) {
    json.beginArray(label.c_str());
    for (double v : {rect.min_x, rect.min_y, rect.max_x, rect.max_y}) json.value(nullptr, v);
    json.endArray();
  }
  json.endObject();
}

std::string stateDumpJson(const EditorState& state, const WidgetRegistry* widgets) {
  JsonWriter json;
  json.beginObject();
  writeCounts(json, state);
  writeEvolution(json, state);
  writeSelection(json, state);
  writeHistory(json, state);
  writeFiles(json, state);
  writeStructure(json, state);
  writeGoals(json, state);
  writeStructureDebug(json, state);
  writeCamera(json, state.camera);
  writeGizmo(json, state);
  writeViewportOverlays(json, state);
  if (widgets) writeWidgets(json, *widgets);
  json.endObject();
  return json.str();
}

}  // namespace gac::editor
