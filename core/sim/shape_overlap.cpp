#include "core/sim/shape_overlap.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/util/vec_math.hpp"

namespace gac::sim {

namespace {

using Axes = std::array<Vec3, 3>;

Axes bodyAxes(const ModelBody& body) {
  return {rotate(body.orientation, {1, 0, 0}), rotate(body.orientation, {0, 1, 0}),
          rotate(body.orientation, {0, 0, 1})};
}

std::array<double, 3> extents(const ModelBody& box, double margin) {
  return {box.half_extents.x + margin, box.half_extents.y + margin, box.half_extents.z + margin};
}

/// Separating-axis test of two oriented boxes (15 candidate axes).
bool boxesOverlap(const ModelBody& a, const ModelBody& b, double margin) {
  const Axes axes_a = bodyAxes(a);
  const Axes axes_b = bodyAxes(b);
  const auto ea = extents(a, margin);
  const auto eb = extents(b, margin);
  const Vec3 offset = b.position - a.position;
  auto separates = [&](Vec3 axis) {
    const double norm = length(axis);
    if (norm < 1e-9) return false;  // parallel edges: covered by the face axes
    axis = (1.0 / norm) * axis;
    double ra = 0.0;
    double rb = 0.0;
    for (int i = 0; i < 3; ++i) {
      ra += ea[i] * std::abs(dot(axes_a[i], axis));
      rb += eb[i] * std::abs(dot(axes_b[i], axis));
    }
    return std::abs(dot(offset, axis)) > ra + rb;
  };
  for (int i = 0; i < 3; ++i)
    if (separates(axes_a[i]) || separates(axes_b[i])) return false;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (separates(cross(axes_a[i], axes_b[j]))) return false;
  return true;
}

bool sphereBoxOverlap(const ModelBody& sphere, const ModelBody& box, double margin) {
  const Axes axes = bodyAxes(box);
  const auto e = extents(box, 0.0);
  const Vec3 offset = sphere.position - box.position;
  double squared = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double local = dot(offset, axes[i]);
    const double outside = std::max(std::abs(local) - e[i], 0.0);
    squared += outside * outside;
  }
  const double reach = sphere.radius + 2.0 * margin;
  return squared <= reach * reach;
}

}  // namespace

bool shapesOverlap(const ModelBody& a, const ModelBody& b, double margin) {
  if (a.shape == BodyShape::Sphere && b.shape == BodyShape::Sphere)
    return length(b.position - a.position) <= a.radius + b.radius + 2.0 * margin;
  if (a.shape == BodyShape::Sphere) return sphereBoxOverlap(a, b, margin);
  if (b.shape == BodyShape::Sphere) return sphereBoxOverlap(b, a, margin);
  return boxesOverlap(a, b, margin);
}

}  // namespace gac::sim
