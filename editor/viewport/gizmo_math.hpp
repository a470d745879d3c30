#pragma once
// The math behind the viewport's move / rotate / resize handles: a drag along an axis
// is a ray-plane intersection projected onto the axis; a rotation is the signed angle
// swept in the plane perpendicular to the axis.

#include <optional>

#include "editor/math/view_math.hpp"

namespace gac::editor {

enum class GizmoMode { Move, Rotate, Resize };

/// Where along `axis` (from `origin`, in units) the ray meets the plane that contains the
/// axis and faces the viewer best; nothing when the ray runs parallel to that plane.
std::optional<double> axisParameterUnderRay(const Ray& ray, Vec3 origin, Vec3 axis, Vec3 view_forward);
/// The point where the ray meets the plane through `point` facing the viewer.
std::optional<Vec3> pointOnViewPlane(const Ray& ray, Vec3 point, Vec3 view_forward);
/// The unit vector from `centre` to where the ray meets the plane perpendicular to `axis`.
std::optional<Vec3> directionInRotationPlane(const Ray& ray, Vec3 centre, Vec3 axis);
/// Signed angle (radians, right-handed about `axis`) from `from` to `to`.
double signedAngle(Vec3 from, Vec3 to, Vec3 axis);
/// Distance in pixels from (px, py) to the segment (ax, ay)-(bx, by).
double distanceToSegment(double px, double py, double ax, double ay, double bx, double by);
/// `value` rounded to the nearest multiple of `step` (step <= 0: unchanged).
double snap(double value, double step);

}  // namespace gac::editor
