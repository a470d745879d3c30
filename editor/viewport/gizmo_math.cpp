#include "editor/viewport/gizmo_math.hpp"

#include <algorithm>

#include "editor/viewport/picking.hpp"

namespace gac::editor {

std::optional<double> axisParameterUnderRay(const Ray& ray, Vec3 origin, Vec3 axis, Vec3 view_forward) {
  axis = normalised(axis);
  Vec3 normal = normalised(cross(axis, cross(view_forward, axis)));
  if (length(normal) == 0.0) return std::nullopt;  // looking straight down the axis
  double denominator = dot(ray.direction, normal);
  if (std::abs(denominator) < 1e-9) return std::nullopt;
  double t = dot(origin - ray.origin, normal) / denominator;
  return dot(ray.at(t) - origin, axis);
}

std::optional<Vec3> pointOnViewPlane(const Ray& ray, Vec3 point, Vec3 view_forward) {
  auto t = intersectPlane(ray, point, view_forward);
  if (!t) return std::nullopt;
  return ray.at(*t);
}

std::optional<Vec3> directionInRotationPlane(const Ray& ray, Vec3 centre, Vec3 axis) {
  axis = normalised(axis);
  double denominator = dot(ray.direction, axis);
  if (std::abs(denominator) < 1e-6) return std::nullopt;
  double t = dot(centre - ray.origin, axis) / denominator;
  Vec3 offset = ray.at(t) - centre;
  offset = offset - axis * dot(offset, axis);
  if (length(offset) < 1e-9) return std::nullopt;
  return normalised(offset);
}

double signedAngle(Vec3 from, Vec3 to, Vec3 axis) {
  return std::atan2(dot(normalised(axis), cross(from, to)), dot(from, to));
}

double distanceToSegment(double px, double py, double ax, double ay, double bx, double by) {
  double dx = bx - ax, dy = by - ay;
  double length_squared = dx * dx + dy * dy;
  double t = length_squared > 0.0 ? std::clamp(((px - ax) * dx + (py - ay) * dy) / length_squared, 0.0, 1.0) : 0.0;
  double cx = ax + t * dx - px, cy = ay + t * dy - py;
  return std::sqrt(cx * cx + cy * cy);
}

double snap(double value, double step) { return step > 0.0 ? std::round(value / step) * step : value; }

}  // namespace gac::editor
