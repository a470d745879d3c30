#include "editor/viewport/camera.hpp"

#include <algorithm>

namespace gac::editor {

namespace {
constexpr double kNearPlane = 0.05;
constexpr double kFarPlane = 2000.0;
}  // namespace

Vec3 OrbitCamera::forward() const {
  double yaw = radians(yaw_deg), pitch = radians(pitch_deg);
  return normalised({-std::sin(yaw) * std::cos(pitch), -std::sin(pitch), -std::cos(yaw) * std::cos(pitch)});
}

Vec3 OrbitCamera::right() const { return normalised(cross(forward(), {0.0, 1.0, 0.0})); }
Vec3 OrbitCamera::up() const { return cross(right(), forward()); }
Vec3 OrbitCamera::eye() const { return target - forward() * distance; }
Mat4 OrbitCamera::view() const { return lookAt(eye(), target, {0.0, 1.0, 0.0}); }

Mat4 OrbitCamera::projection(double aspect) const {
  return perspective(radians(fov_y_deg), aspect, kNearPlane, kFarPlane);
}

void OrbitCamera::orbit(double dx_pixels, double dy_pixels) {
  yaw_deg -= dx_pixels * 0.4;
  pitch_deg = std::clamp(pitch_deg + dy_pixels * 0.4, -89.0, 89.0);
}

void OrbitCamera::pan(double dx_pixels, double dy_pixels, double viewport_height) {
  double units_per_pixel = 2.0 * distance * std::tan(radians(fov_y_deg) / 2.0) / std::max(1.0, viewport_height);
  target = target - right() * (dx_pixels * units_per_pixel) + up() * (dy_pixels * units_per_pixel);
}

void OrbitCamera::zoom(double steps) { distance = std::clamp(distance * std::pow(0.88, steps), 0.5, 1000.0); }

void OrbitCamera::moveOnGround(double forward_units, double right_units) {
  Vec3 flat_forward = normalised(Vec3{forward().x, 0.0, forward().z});
  Vec3 flat_right = normalised(Vec3{right().x, 0.0, right().z});
  target = target + flat_forward * forward_units + flat_right * right_units;
}

void OrbitCamera::frame(Vec3 centre, double radius) {
  target = centre;
  distance = std::max(1.0, radius / std::sin(radians(fov_y_deg) / 2.0) * 1.2);
}

Ray OrbitCamera::rayThroughPixel(const PixelRect& rect, double px, double py) const {
  double ndc_x = 2.0 * (px - rect.x) / rect.width - 1.0;
  double ndc_y = 1.0 - 2.0 * (py - rect.y) / rect.height;
  double tan_half = std::tan(radians(fov_y_deg) / 2.0);
  double aspect = rect.width / rect.height;
  Vec3 direction = forward() + right() * (ndc_x * tan_half * aspect) + up() * (ndc_y * tan_half);
  return {eye(), normalised(direction)};
}

bool OrbitCamera::project(const PixelRect& rect, Vec3 p, double& px, double& py) const {
  Mat4 clip_from_world = projection(rect.width / rect.height) * view();
  auto h = transformHomogeneous(clip_from_world, p);
  if (h[3] <= kNearPlane * 0.5) return false;
  px = rect.x + (h[0] / h[3] * 0.5 + 0.5) * rect.width;
  py = rect.y + (0.5 - h[1] / h[3] * 0.5) * rect.height;
  return true;
}

OrbitCamera OrbitCamera::fromView(const EditorView& view) {
  OrbitCamera camera;
  camera.target = view.orbit_target;
  camera.distance = view.orbit_distance;
  camera.yaw_deg = view.orbit_yaw_deg;
  camera.pitch_deg = view.orbit_pitch_deg;
  return camera;
}

EditorView OrbitCamera::toView() const { return {target, distance, yaw_deg, pitch_deg}; }

}  // namespace gac::editor
