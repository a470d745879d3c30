#pragma once
// What the user has selected: bodies (in click order, so "Add hinge" knows which two),
// or one joint. Indices into the document's Structure.

#include <algorithm>
#include <cstddef>
#include <vector>

#include "core/model/structure.hpp"

namespace gac::editor {

enum class SelectionKind { None, Bodies, Hinge, FixedJoint };

struct Selection {
  SelectionKind kind = SelectionKind::None;
  std::vector<std::size_t> bodies;  // in the order they were picked
  std::size_t joint = 0;            // hinge or fixed joint index

  void clear() { *this = {}; }
  void selectBody(std::size_t index) { *this = {SelectionKind::Bodies, {index}, 0}; }
  /// Adds a body to the selection, or removes it if it was selected (ctrl-click).
  void toggleBody(std::size_t index) {
    if (kind != SelectionKind::Bodies) *this = {SelectionKind::Bodies, {}, 0};
    auto found = std::find(bodies.begin(), bodies.end(), index);
    if (found != bodies.end()) bodies.erase(found);
    else bodies.push_back(index);
    if (bodies.empty()) kind = SelectionKind::None;
  }
  void selectHinge(std::size_t index) { *this = {SelectionKind::Hinge, {}, index}; }
  void selectFixedJoint(std::size_t index) { *this = {SelectionKind::FixedJoint, {}, index}; }
  bool hasBody(std::size_t index) const {
    return kind == SelectionKind::Bodies && std::find(bodies.begin(), bodies.end(), index) != bodies.end();
  }
  /// The body the inspector and gizmo work on: the last picked.
  const std::size_t* primaryBody() const {
    return kind == SelectionKind::Bodies && !bodies.empty() ? &bodies.back() : nullptr;
  }
  /// Drops indices that no longer exist (after undo or delete).
  void clampTo(const Structure& structure) {
    std::erase_if(bodies, [&](std::size_t i) { return i >= structure.bodies.size(); });
    if (kind == SelectionKind::Bodies && bodies.empty()) kind = SelectionKind::None;
    if (kind == SelectionKind::Hinge && joint >= structure.hinges.size()) kind = SelectionKind::None;
    if (kind == SelectionKind::FixedJoint && joint >= structure.fixed_joints.size()) kind = SelectionKind::None;
  }
};

/// Which pose the goal editor works on: none (the character's start), a key-pose, or the
/// final pose (the thesis' position goals at the end of the animation).
struct PoseRef {
  enum class Kind { None, KeyPose, Final };
  Kind kind = Kind::None;
  std::size_t index = 0;  // key-pose index when kind == KeyPose
  bool active() const { return kind != Kind::None; }
  friend bool operator==(const PoseRef&, const PoseRef&) = default;
};

}  // namespace gac::editor
