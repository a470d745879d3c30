#pragma once
// --dump-state: the editor's state as JSON, for tests and automation. Top-level keys
// (always present): body_count, joint_count, hinge_count, fixed_joint_count,
// key_pose_count, position_goal_count, generation, best_fitness, evolution_running,
// selected, selected_kind, dirty, undo_count, redo_count, document_path; then detail
// sections (bodies with their window position "screen" [x, y, 0], hinges, fixed_joints,
// key_poses, position_goals, camera, ...).
// New features add a section function in state_dump.cpp; keys are never renamed.

#include <string>

#include "editor/editor_state.hpp"

namespace gac::editor {

class WidgetRegistry;

/// The whole dump as a JSON document; with `widgets`, also where each labelled widget was
/// drawn in the last frame ("widgets": {LABEL: [min_x, min_y, max_x, max_y]}).
std::string stateDumpJson(const EditorState& state, const WidgetRegistry* widgets = nullptr);

}  // namespace gac::editor
