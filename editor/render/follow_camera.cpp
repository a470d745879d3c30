#include "editor/render/follow_camera.hpp"

#include <algorithm>
#include <cmath>

namespace gac::editor {

namespace {

/// Half the diagonal of a box, or a sphere's radius: how far the body reaches from its origin.
double bodyReach(const sim::ModelBody& body) {
  return body.shape == BodyShape::Sphere ? body.radius : length(body.half_extents);
}

}  // namespace

OrbitCamera FollowCamera::at(const sim::SimFrame& frame) const {
  OrbitCamera camera = base;
  camera.target = {frame.com.x, target_height, frame.com.z};
  return camera;
}

FollowCamera planFollowCamera(const EditorView& view, const sim::Model& model, const sim::Trajectory& trajectory,
                              double aspect) {
  FollowCamera plan;
  plan.base = OrbitCamera::fromView(view);
  double radius = 1.0;
  double height_sum = 0.0;
  int counted = 0;
  for (const sim::SimFrame& frame : trajectory.frames) {
    if (!std::isfinite(frame.com.y)) continue;
    height_sum += frame.com.y;
    ++counted;
    for (int b : model.com_bodies) {
      const Vec3 offset = frame.positions[static_cast<std::size_t>(b)] - frame.com;
      radius = std::max(radius, length(offset) + bodyReach(model.bodies[static_cast<std::size_t>(b)]));
    }
  }
  plan.target_height = counted > 0 ? height_sum / counted : model.initial_com.y;
  // The aim may sit above or below the COM of a frame: allow for the largest difference.
  double drift = 0.0;
  for (const sim::SimFrame& frame : trajectory.frames)
    if (std::isfinite(frame.com.y)) drift = std::max(drift, std::abs(frame.com.y - plan.target_height));
  radius += drift;
  const double half_vertical = radians(plan.base.fov_y_deg) / 2.0;
  const double half_horizontal = std::atan(std::tan(half_vertical) * std::max(aspect, 0.05));
  plan.base.distance = radius / std::sin(std::min(half_vertical, half_horizontal)) * 1.05;
  return plan;
}

}  // namespace gac::editor
