#pragma once
// The character and its surroundings: rigid bodies and the joints between them
// (thesis appendix A.1, Structure.xml).

#include <optional>
#include <string>
#include <vector>

#include "core/model/vec3.hpp"
#include "core/util/diagnostics.hpp"

namespace gac {

enum class BodyShape { Box, Sphere };

struct Body {
  std::string name;
  std::string material = "cube";        // thesis Ogre material name, kept for round trips
  Colour colour;                        // what the editor draws
  BodyShape shape = BodyShape::Box;
  Vec3 position;                        // world position of the body's frame
  AngleAxis orientation;                // degrees
  Vec3 com_offset;                      // centre of mass in the body frame
  double mass = 1.0;                    // kg
  Vec3 half_extents{0.5, 0.5, 0.5};     // boxes only
  double radius = 0.5;                  // spheres only
  bool is_static = false;               // never moves (goal posts, obstacles)
  SourceRef source;                     // where it was read from, for messages
  friend bool operator==(const Body& a, const Body& b) {
    return a.name == b.name && a.material == b.material && a.colour == b.colour && a.shape == b.shape &&
           a.position == b.position && a.orientation == b.orientation && a.com_offset == b.com_offset &&
           a.mass == b.mass && a.half_extents == b.half_extents && a.radius == b.radius &&
           a.is_static == b.is_static;
  }
};

/// A one-degree-of-freedom revolute joint; limits with low == high mean unlimited.
struct HingeJoint {
  std::string name;
  std::string body0;
  std::string body1;
  Vec3 anchor;                          // world position of the pivot
  Vec3 axis{1.0, 0.0, 0.0};             // world rotation axis
  double limit_low_deg = 0.0;
  double limit_high_deg = 0.0;
  double max_force = 100.0;             // motor's maximum torque
  SourceRef source;
  bool isLimited() const { return limit_low_deg != limit_high_deg; }
  friend bool operator==(const HingeJoint& a, const HingeJoint& b) {
    return a.name == b.name && a.body0 == b.body0 && a.body1 == b.body1 && a.anchor == b.anchor &&
           a.axis == b.axis && a.limit_low_deg == b.limit_low_deg && a.limit_high_deg == b.limit_high_deg &&
           a.max_force == b.max_force;
  }
};

/// Welds two bodies together.
struct FixedJoint {
  std::string name;                     // optional in the thesis file
  std::string body0;
  std::string body1;
  SourceRef source;
  friend bool operator==(const FixedJoint& a, const FixedJoint& b) {
    return a.name == b.name && a.body0 == b.body0 && a.body1 == b.body1;
  }
};

struct Structure {
  std::vector<Body> bodies;
  std::vector<HingeJoint> hinges;
  std::vector<FixedJoint> fixed_joints;

  /// Index of the body with that name, if any.
  std::optional<std::size_t> findBody(const std::string& name) const;
  /// Index of the hinge with that name, if any.
  std::optional<std::size_t> findHinge(const std::string& name) const;
  friend bool operator==(const Structure& a, const Structure& b) {
    return a.bodies == b.bodies && a.hinges == b.hinges && a.fixed_joints == b.fixed_joints;
  }
};

}  // namespace gac
