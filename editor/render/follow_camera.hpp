#pragma once
// The camera of exported video and filmstrips: the document's view direction (orbit yaw
// and pitch), aimed at the character's centre of mass in every frame, from one distance
// that keeps the whole character in the picture throughout the animation.

#include "core/model/project.hpp"
#include "core/sim/model.hpp"
#include "core/sim/trajectory.hpp"
#include "editor/viewport/camera.hpp"

namespace gac::editor {

struct FollowCamera {
  OrbitCamera base;        // yaw, pitch, field of view and distance
  double target_height = 0.0;  // the aim's height: the mean COM height, so the picture does not bob

  /// The camera for `frame`: aimed at its COM (at target_height).
  OrbitCamera at(const sim::SimFrame& frame) const;
};

/// The follow camera for `trajectory` seen through pictures of `aspect` (width / height).
FollowCamera planFollowCamera(const EditorView& view, const sim::Model& model, const sim::Trajectory& trajectory,
                              double aspect);

}  // namespace gac::editor
