#include "editor/panels/walking_inspector.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <utility>

#include "core/model/enum_names.hpp"
#include "editor/gui/property_widgets.hpp"
#include "editor/gui/widgets.hpp"
#include "editor/panels/goal_inspector.hpp"

namespace gac::editor {

namespace {

/// A combo of the structure's hinges.
bool editHingeReference(const char* label, std::string& hinge, const Structure& structure) {
  bool changed = false;
  const bool open = ImGui::BeginCombo(label, hinge.empty() ? "(none)" : hinge.c_str());
  gui::recordLastItem(label);
  if (open) {
    for (const HingeJoint& candidate : structure.hinges)
      if (ImGui::Selectable(candidate.name.c_str(), candidate.name == hinge)) hinge = candidate.name, changed = true;
    ImGui::EndCombo();
  }
  return changed;
}

/// Before a checkbox of a row of them: stays on the row while the checkbox fits, so a long
/// list wraps instead of running off the inspector.
void sameLineIfFits(const char* label) {
  const float width = ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x + ImGui::CalcTextSize(label).x;
  ImGui::SameLine();
  if (ImGui::GetContentRegionAvail().x < width) ImGui::NewLine();
}

bool paired(const ControllerSettings& controller, const std::string& hinge) {
  return std::any_of(controller.mirrored.begin(), controller.mirrored.end(),
                     [&](const MirroredJoints& pair) { return pair.left == hinge || pair.right == hinge; });
}

/// The name with "left" (or "Left", "LEFT") in it turned into "right" the same way; "" if
/// it holds no "left".
std::string rightNameOf(const std::string& left) {
  for (const auto& [from, to] : {std::pair{"left", "right"}, std::pair{"Left", "Right"}, std::pair{"LEFT", "RIGHT"}}) {
    const auto at = left.find(from);
    if (at != std::string::npos) return left.substr(0, at) + to + left.substr(at + 4);
  }
  return "";
}

/// Pairs every controlled "left" joint not yet paired with the controlled joint named alike
/// with "right" in its place; returns how many pairs it added.
int pairLeftAndRightByName(Task& task) {
  int added = 0;
  const auto& joints = task.controlled_joints;
  for (const std::string& left : joints) {
    const std::string right = rightNameOf(left);
    if (right.empty() || paired(task.controller, left) || paired(task.controller, right)) continue;
    if (std::find(joints.begin(), joints.end(), right) == joints.end()) continue;
    task.controller.mirrored.push_back({left, right});
    ++added;
  }
  return added;
}

void drawMirroredPairs(EditorState& state) {
  Task& task = state.project.task;
  auto& pairs = task.controller.mirrored;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    ImGui::PushID(static_cast<int>(i));
    char left[32], right[32];
    std::snprintf(left, sizeof left, "Pair %zu left", i + 1);
    std::snprintf(right, sizeof right, "Pair %zu right", i + 1);
    bool changed = editHingeReference(left, pairs[i].left, state.project.structure);
    changed |= editHingeReference(right, pairs[i].right, state.project.structure);
    if (changed) state.noteEdit("Change mirrored pair");
    if (gui::button("Remove pair")) {
      pairs.erase(pairs.begin() + static_cast<std::ptrdiff_t>(i));
      state.noteEdit("Remove mirrored pair");
      ImGui::PopID();
      break;
    }
    ImGui::PopID();
  }
  if (gui::button("Pair left and right by name")) {
    const int added = pairLeftAndRightByName(task);
    if (added > 0) state.noteEdit("Pair left and right joints");
    char message[96];
    std::snprintf(message, sizeof message, "%d mirrored pair%s added", added, added == 1 ? "" : "s");
    state.setStatus(message);
  }
  gui::helpMarker("A right joint moves like its left one half a cycle later, from the left one's genes: the gait is "
                  "symmetric by construction and the genome shorter. \"By name\" pairs every controlled joint whose "
                  "name holds \"left\" with the one holding \"right\" instead.");
  ImGui::SameLine();
  if (gui::button("Add pair")) {
    pairs.push_back({});
    state.noteEdit("Add mirrored pair");
  }
}

void drawBalance(EditorState& state) {
  BalanceFeedback& balance = state.project.task.controller.balance;
  bool on = !balance.body.empty();
  if (gui::checkbox("Balance feedback", &on)) {
    const auto& bodies = state.project.structure.bodies;
    const auto torso = std::find_if(bodies.begin(), bodies.end(), [](const Body& b) { return b.name == "torso"; });
    balance.body = !on ? "" : torso != bodies.end() ? torso->name : bodies.empty() ? "" : bodies.front().name;
    state.noteEdit("Toggle balance feedback");
  }
  gui::helpMarker(
      "Every joint adds gain x signal to its pattern, each gain a gene: the body's forward lean (pitch), "
      "its rate, the forward speed minus the wanted speed, its sideways lean (roll) and its rate, how far "
      "the centre of mass is ahead of the feet on the ground, and how far it is ahead of where the wanted "
      "speed would have taken it (distance error), and how far the body is above its start height "
      "(height error), how far it has turned toward the side (heading) and drifted sideways (lateral "
      "error); left and right legs answer the sideways ones in opposite ways. This is what keeps a walker from falling "
      "once it moves.");
  if (balance.body.empty()) return;
  bool changed = gui::editBodyReference("Balance body", balance.body, state.project.structure, false);
  ImGui::TextUnformatted("Feed back:");
  for (std::size_t index = 0; index < kBalanceSignalCount; ++index) {
    const auto signal = static_cast<BalanceSignal>(index);
    std::string label(toString(signal));
    std::replace(label.begin(), label.end(), '_', ' ');
    sameLineIfFits(label.c_str());
    auto& signals = balance.signals;
    bool used = std::find(signals.begin(), signals.end(), signal) != signals.end();
    if (gui::checkbox(label.c_str(), &used)) {
      if (used) signals.push_back(signal);
      else std::erase(signals, signal);
      std::sort(signals.begin(), signals.end());
      changed = true;
    }
  }
  changed |= gui::editDouble("Largest gain", balance.max_gain, 0.01f, 0.0, 1000.0);
  changed |= gui::editDouble("Wanted forward speed (m/s)", balance.forward_speed, 0.05f, -1000.0, 1000.0);
  changed |= gui::checkbox("Stance and swing legs", &balance.by_leg);
  gui::helpMarker(
      "A leg's joints (the joints with one foot below them) feed back the lean while the foot is down, "
      "keeping the torso up, and the speed and centre-of-mass offset while it is up, placing the foot (as "
      "SIMBICON does); in between, both in part. Joints without a foot below feed back every signal.");
  if (changed) state.noteEdit("Change balance feedback");
}

void drawFeet(EditorState& state) {
  Task& task = state.project.task;
  ImGui::TextUnformatted("Feet:");
  for (const Body& body : state.project.structure.bodies) {
    sameLineIfFits(body.name.c_str());
    auto& feet = task.foot_bodies;
    bool foot = std::find(feet.begin(), feet.end(), body.name) != feet.end();
    ImGui::PushID(body.name.c_str());
    const bool clicked = ImGui::Checkbox(body.name.c_str(), &foot);
    gui::recordLastItem(("Foot " + body.name).c_str());
    ImGui::PopID();
    if (clicked) {
      if (foot) feet.push_back(body.name);
      else std::erase(feet, body.name);
      state.noteEdit("Change feet");
    }
  }
}

}  // namespace

void drawControllerInspector(EditorState& state) {
  Task& task = state.project.task;
  ControllerSettings& controller = task.controller;
  ImGui::TextDisabled("How a genome drives the joints");
  gui::helpMarker("Thesis: each controlled joint its own sinusoid (amplitude, "
                  "frequency, phase). Gait: one rhythm for the whole body, an offset per joint, mirrored left and "
                  "right legs and balance feedback: what makes walkers walk (docs/valuation.md).");
  ControllerKind kind = controller.kind;
  if (gui::radioButton("Thesis: a sinusoid per joint", kind == ControllerKind::Thesis)) kind = ControllerKind::Thesis;
  if (gui::radioButton("Gait: one rhythm, closed loop", kind == ControllerKind::Gait)) kind = ControllerKind::Gait;
  if (kind != controller.kind) {
    controller.kind = kind;
    state.noteEdit("Change controller");
  }
  if (controller.kind == ControllerKind::Gait) {
    bool changed = gui::editDouble("Tracking gain (1/s)", controller.tracking_gain, 0.1f, 0.0, 1000.0);
    changed |= gui::editDouble("Ramp-in (s)", controller.ramp_seconds, 0.01f, 0.0, 1000.0);
    if (changed) state.noteEdit("Change controller");
    drawMirroredPairs(state);
    drawBalance(state);
  }
  ImGui::TextDisabled("genome %zu genes", task.genomeLength());
}

void drawFallCheckInspector(EditorState& state) {
  Task& task = state.project.task;
  ImGui::TextDisabled("What counts as a fall");
  gui::helpMarker(
      "When a character counts as fallen: a body tilted too far from upright or too low, or a body that "
      "is not a foot touching the ground. Each check (every check interval) that finds it fallen adds "
      "the fall penalty.");
  for (std::size_t i = 0; i < task.upright.size(); ++i) {
    UprightRequirement& requirement = task.upright[i];
    ImGui::PushID(static_cast<int>(i));
    bool changed = gui::editBodyReference("Keep upright", requirement.body, state.project.structure, false);
    changed |= gui::editDouble("Max tilt (deg)", requirement.max_tilt_deg, 0.5f, 0.1, 180.0, "%.1f");
    changed |= gui::editDouble("Min height (m)", requirement.min_height, 0.01f, 0.0, 1e6);
    if (changed) state.noteEdit("Change upright requirement");
    if (gui::button("Remove upright requirement")) {
      task.upright.erase(task.upright.begin() + static_cast<std::ptrdiff_t>(i));
      state.noteEdit("Remove upright requirement");
      ImGui::PopID();
      break;
    }
    ImGui::PopID();
  }
  if (gui::button("Add upright requirement") && !state.project.structure.bodies.empty()) {
    UprightRequirement requirement;
    requirement.body = selectedOrFirstBodyName(state);
    task.upright.push_back(requirement);
    state.noteEdit("Add upright requirement");
  }
  if (gui::checkbox("Only the feet touch the ground", &task.only_feet_touch_ground)) state.noteEdit("Toggle feet only");
  drawFeet(state);
  if (gui::checkbox("End the animation at a fall", &task.end_when_fallen)) state.noteEdit("Toggle end when fallen");
  gui::helpMarker("A fallen character does not get up: the animation ends there and every check left counts as fallen "
                  "too. The ranking is the one a full run gives, for a fraction of the physics.");
  if (gui::editDouble("Penalty per fallen check", task.fall_penalty_per_violation, 0.001f, 0.0, 1e6, "%.4f"))
    state.noteEdit("Change fall penalty");
  gui::helpMarker("Added for each check at which the character has fallen. With the walkers' 50 checks in 5 s, 0.02 "
                  "makes a fall at the start cost what standing still costs (1 standard distance), so a walker that "
                  "gets far and falls late still ranks ahead of one that stands.");
}

}  // namespace gac::editor
