// The timeline: the animation from 0 to Task::duration(), key-poses as diamonds, the
// final pose at the end. Click the track to move the time cursor, click a marker to
// edit that pose, drag a key-pose marker to change its time.

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "editor/edit/pose_targets.hpp"
#include "editor/editor_actions.hpp"
#include "editor/gui/property_widgets.hpp"
#include "editor/gui/widgets.hpp"
#include "editor/panels/panels.hpp"

namespace gac::editor {

namespace {

constexpr float kMarkerSize = 8.0f;
const ImU32 kKeyPoseColour = IM_COL32(240, 190, 70, 255);
const ImU32 kFinalPoseColour = IM_COL32(120, 235, 140, 255);
const ImU32 kActiveColour = IM_COL32(255, 255, 255, 255);

void diamond(ImDrawList* draw, ImVec2 c, float s, ImU32 fill, bool outline) {
  draw->AddQuadFilled(ImVec2(c.x, c.y - s), ImVec2(c.x + s, c.y), ImVec2(c.x, c.y + s), ImVec2(c.x - s, c.y), fill);
  if (outline)
    draw->AddQuad(ImVec2(c.x, c.y - s - 2), ImVec2(c.x + s + 2, c.y), ImVec2(c.x, c.y + s + 2), ImVec2(c.x - s - 2, c.y),
                  kActiveColour, 2.0f);
}

/// A tick spacing (seconds) that gives labels about every 80 pixels.
double tickSpacing(double duration, float width) {
  double raw = duration * 80.0 / std::max(1.0f, width);
  double base = std::pow(10.0, std::floor(std::log10(std::max(raw, 1e-6))));
  for (double factor : {1.0, 2.0, 5.0, 10.0})
    if (base * factor >= raw) return base * factor;
  return base * 10.0;
}

}  // namespace

void drawTimelinePanel(EditorState& state) {
  Task& task = state.project.task;
  double duration = std::max(task.duration(), 1e-6);
  if (gui::button("Add key-pose")) addKeyPoseAction(state);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(110);
  double time = state.timeline_time;
  if (gui::editDouble("Time (s)", time, 0.01f, 0.0, duration, "%.2f s")) state.timeline_time = time;
  ImGui::SameLine();
  if (gui::button("Start pose")) selectPoseAction(state, {});
  ImGui::SameLine();
  if (gui::button("Final pose")) selectPoseAction(state, {PoseRef::Kind::Final, 0});
  ImGui::SameLine();
  // What the track holds, as long as it fits in what is left of the row (never cut off).
  char summary[128];
  const std::size_t count = task.key_poses.size();
  std::snprintf(summary, sizeof summary, "%zu key-pose%s, animation %.2f s", count, count == 1 ? "" : "s", task.duration());
  if (ImGui::CalcTextSize(summary).x > ImGui::GetContentRegionAvail().x)
    std::snprintf(summary, sizeof summary, "%zu key-pose%s, %.2f s", count, count == 1 ? "" : "s", task.duration());
  if (ImGui::CalcTextSize(summary).x > ImGui::GetContentRegionAvail().x)
    std::snprintf(summary, sizeof summary, "%.2f s", task.duration());
  ImGui::TextDisabled("%s", summary);
  gui::recordLastItem(summary);  // scripts (and tests) find it by what it says

  // The track.
  ImDrawList* draw = ImGui::GetWindowDrawList();
  ImVec2 origin = ImGui::GetCursorScreenPos();
  float width = ImGui::GetContentRegionAvail().x;
  float height = std::max(40.0f, ImGui::GetContentRegionAvail().y);
  float left = origin.x + 14.0f, right = origin.x + width - 14.0f;
  auto x_of = [&](double t) { return left + static_cast<float>(t / duration) * (right - left); };
  auto t_of = [&](float x) { return std::clamp(static_cast<double>((x - left) / (right - left)) * duration, 0.0, duration); };
  ImGui::InvisibleButton("##track", ImVec2(width, height));
  bool track_hovered = ImGui::IsItemHovered();
  bool track_active = ImGui::IsItemActive();
  draw->AddRectFilled(origin, ImVec2(origin.x + width, origin.y + height), IM_COL32(26, 28, 32, 255), 4.0f);
  float ruler_y = origin.y + 18.0f, lane_y = origin.y + height * 0.62f;
  double spacing = tickSpacing(duration, right - left);
  for (double t = 0.0; t <= duration + 1e-9; t += spacing) {
    float x = x_of(t);
    draw->AddLine(ImVec2(x, ruler_y), ImVec2(x, origin.y + height - 6), IM_COL32(60, 64, 72, 255));
    char label[32];
    std::snprintf(label, sizeof label, "%.*f", spacing < 1.0 ? 1 : 0, t);
    draw->AddText(ImVec2(x + 3, origin.y + 2), IM_COL32(150, 155, 165, 255), label);
  }
  draw->AddLine(ImVec2(left, lane_y), ImVec2(right, lane_y), IM_COL32(90, 96, 108, 255), 2.0f);

  // Markers: hit-test before drawing so a click on one edits that pose.
  ImVec2 mouse = ImGui::GetIO().MousePos;
  std::optional<PoseRef> hovered_marker;
  for (std::size_t i = 0; i < task.key_poses.size(); ++i) {
    ImVec2 c(x_of(task.key_poses[i].time), lane_y);
    char label[32];
    std::snprintf(label, sizeof label, "Key-pose %zu", i + 1);
    gui::recordRect(label, ImVec2(c.x - kMarkerSize, c.y - kMarkerSize), ImVec2(c.x + kMarkerSize, c.y + kMarkerSize));
    if (std::abs(mouse.x - c.x) <= kMarkerSize + 2 && std::abs(mouse.y - c.y) <= kMarkerSize + 2)
      hovered_marker = PoseRef{PoseRef::Kind::KeyPose, i};
  }
  ImVec2 final_centre(x_of(duration), lane_y);
  gui::recordRect("Final pose marker", ImVec2(final_centre.x - kMarkerSize, final_centre.y - kMarkerSize),
                  ImVec2(final_centre.x + kMarkerSize, final_centre.y + kMarkerSize));
  if (!hovered_marker && std::abs(mouse.x - final_centre.x) <= kMarkerSize + 2 &&
      std::abs(mouse.y - final_centre.y) <= kMarkerSize + 2)
    hovered_marker = PoseRef{PoseRef::Kind::Final, 0};

  if (track_hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    if (hovered_marker) selectPoseAction(state, *hovered_marker);
    else state.timeline_time = t_of(mouse.x);
  }
  // Dragging the active key-pose's marker changes its time, between its neighbours.
  if (track_active && ImGui::IsMouseDragging(ImGuiMouseButton_Left, 2.0f)) {
    if (state.active_pose.kind == PoseRef::Kind::KeyPose && state.active_pose.index < task.key_poses.size() &&
        std::abs(ImGui::GetIO().MouseClickedPos[0].x - x_of(state.timeline_time)) <= kMarkerSize + 2) {
      std::size_t i = state.active_pose.index;
      double low = i > 0 ? task.key_poses[i - 1].time : 0.0;
      double high = i + 1 < task.key_poses.size() ? task.key_poses[i + 1].time : duration;
      task.key_poses[i].time = std::clamp(t_of(mouse.x), low, high);
      state.timeline_time = task.key_poses[i].time;
      state.noteEdit("Move key-pose");
    } else if (!state.active_pose.active()) {
      state.timeline_time = t_of(mouse.x);
    }
  }

  for (std::size_t i = 0; i < task.key_poses.size(); ++i) {
    bool active = state.active_pose == PoseRef{PoseRef::Kind::KeyPose, i};
    diamond(draw, ImVec2(x_of(task.key_poses[i].time), lane_y), kMarkerSize, kKeyPoseColour, active);
  }
  diamond(draw, final_centre, kMarkerSize + 1, kFinalPoseColour, state.active_pose.kind == PoseRef::Kind::Final);
  draw->AddText(ImVec2(final_centre.x - 60, lane_y + 12), kFinalPoseColour, "final pose");
  float cursor = x_of(std::clamp(state.timeline_time, 0.0, duration));
  draw->AddLine(ImVec2(cursor, ruler_y - 4), ImVec2(cursor, origin.y + height - 4), IM_COL32(90, 160, 255, 255), 2.0f);
  draw->AddTriangleFilled(ImVec2(cursor - 5, ruler_y - 6), ImVec2(cursor + 5, ruler_y - 6), ImVec2(cursor, ruler_y + 1),
                          IM_COL32(90, 160, 255, 255));
  if (hovered_marker && track_hovered) {
    double t = poseTime(task, *hovered_marker);
    ImGui::SetTooltip(hovered_marker->kind == PoseRef::Kind::Final ? "Final pose at %.2f s" : "Key-pose at %.2f s (drag to move)", t);
  }
}

}  // namespace gac::editor
