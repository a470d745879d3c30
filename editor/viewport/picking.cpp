#include "editor/viewport/picking.hpp"

#include <algorithm>
#include <limits>

namespace gac::editor {

std::optional<double> intersectBox(const Ray& ray, Vec3 centre, const Quat& orientation, Vec3 half_extents) {
  // Slab test in the box's own frame.
  Quat to_local = conjugate(orientation);
  Vec3 origin = rotate(to_local, ray.origin - centre);
  Vec3 direction = rotate(to_local, ray.direction);
  double t_near = -std::numeric_limits<double>::infinity();
  double t_far = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 3; ++axis) {
    double o = component(origin, axis), d = component(direction, axis), h = component(half_extents, axis);
    if (std::abs(d) < 1e-12) {
      if (o < -h || o > h) return std::nullopt;
      continue;
    }
    double t0 = (-h - o) / d, t1 = (h - o) / d;
    if (t0 > t1) std::swap(t0, t1);
    t_near = std::max(t_near, t0);
    t_far = std::min(t_far, t1);
    if (t_near > t_far) return std::nullopt;
  }
  if (t_far < 0.0) return std::nullopt;
  return t_near >= 0.0 ? t_near : t_far;
}

std::optional<double> intersectSphere(const Ray& ray, Vec3 centre, double radius) {
  Vec3 offset = ray.origin - centre;
  double b = dot(offset, ray.direction);
  double c = dot(offset, offset) - radius * radius;
  double discriminant = b * b - c;
  if (discriminant < 0.0) return std::nullopt;
  double root = std::sqrt(discriminant);
  double t = -b - root;
  if (t < 0.0) t = -b + root;
  if (t < 0.0) return std::nullopt;
  return t;
}

std::optional<double> intersectPlane(const Ray& ray, Vec3 point, Vec3 normal) {
  double denominator = dot(ray.direction, normal);
  if (std::abs(denominator) < 1e-9) return std::nullopt;
  double t = dot(point - ray.origin, normal) / denominator;
  if (t < 0.0) return std::nullopt;
  return t;
}

std::optional<double> intersectBody(const Ray& ray, const Body& body) {
  if (body.shape == BodyShape::Sphere) return intersectSphere(ray, body.position, body.radius);
  return intersectBox(ray, body.position, quatFromAngleAxis(body.orientation), body.half_extents);
}

std::optional<PickHit> pickBody(const Ray& ray, const Structure& structure) {
  std::optional<PickHit> best;
  for (std::size_t i = 0; i < structure.bodies.size(); ++i) {
    auto t = intersectBody(ray, structure.bodies[i]);
    if (t && (!best || *t < best->distance)) best = PickHit{i, *t};
  }
  return best;
}

}  // namespace gac::editor
