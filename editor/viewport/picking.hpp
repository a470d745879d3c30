#pragma once
// Ray casts against the character's shapes, for clicking bodies in the viewport.

#include <optional>

#include "core/model/structure.hpp"
#include "editor/math/view_math.hpp"

namespace gac::editor {

/// Distance along the ray to an oriented box (centre, rotation, half-extents), if hit.
std::optional<double> intersectBox(const Ray& ray, Vec3 centre, const Quat& orientation, Vec3 half_extents);
/// Distance along the ray to a sphere, if hit (from inside: the exit point).
std::optional<double> intersectSphere(const Ray& ray, Vec3 centre, double radius);
/// Distance along the ray to the plane through `point` with `normal`, if hit in front.
std::optional<double> intersectPlane(const Ray& ray, Vec3 point, Vec3 normal);
/// Distance along the ray to one body as it is placed in the structure.
std::optional<double> intersectBody(const Ray& ray, const Body& body);

struct PickHit {
  std::size_t body = 0;  // index into Structure::bodies
  double distance = 0.0;
};

/// The nearest body the ray hits, if any.
std::optional<PickHit> pickBody(const Ray& ray, const Structure& structure);

}  // namespace gac::editor
