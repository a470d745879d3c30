#pragma once
// The compiled, immutable form of a Project that every evaluation reads (the second of the
// three data tiers): validated, indices instead of names, radians, everything precomputed.
// Built by compile() (core/sim/compile.hpp); shared read-only by all threads.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/model/evolution_settings.hpp"
#include "core/model/genome_layout.hpp"
#include "core/model/scene.hpp"
#include "core/model/structure.hpp"
#include "core/model/vec3.hpp"
#include "core/util/diagnostics.hpp"

namespace gac::sim {

struct ModelBody {
  std::string name;
  BodyShape shape = BodyShape::Box;
  Vec3 half_extents;            // boxes only
  double radius = 0.0;          // spheres only
  bool is_static = false;
  double mass = 0.0;            // kg; 0 for static bodies
  Vec3 inertia;                 // kg m^2: principal moments about the COM, body axes (of the shape)
  Vec3 com_offset;              // centre of mass in the body frame
  Vec3 position;                // initial world position of the body frame (structure offset applied)
  Quat orientation;             // initial world orientation
  Vec3 com_position;            // initial world position of the centre of mass
  int group = -1;               // index into Model::groups; -1 for static bodies
  int link = -1;                // -1: the group's base (root); else its link index in the multibody
  SourceRef source;
};

/// A revolute joint. Its angle is the rotation of body1 relative to body0 about `axis`
/// (right-hand rule), zero in the initial pose, whichever body is nearer the root.
struct ModelHinge {
  std::string name;
  int body0 = -1;
  int body1 = -1;
  Vec3 anchor;                  // initial world pivot
  Vec3 axis;                    // initial world axis, unit length
  bool limited = false;
  double limit_low = 0.0;       // radians
  double limit_high = 0.0;      // radians
  double max_force = 0.0;       // motor's maximum torque (N m)
  int group = -1;               // the multibody it belongs to
  int link = -1;                // the link whose joint it is (the child side)
  bool body1_is_child = true;   // false: the tree runs body1 -> body0 and Bullet's axis is -axis
  int controlled = -1;          // index into Model::controlled_hinges, -1 if not controlled
  SourceRef source;
};

/// One non-root body of a group, in Bullet's link order (parents before children).
/// Frames are at each body's centre of mass with the body's orientation.
struct ModelLink {
  int body = -1;
  int parent_link = -1;         // -1 = the group's base
  int hinge = -1;               // -1 = welded by a fixed joint
  Quat rot_parent_to_this;      // rotates parent-frame vectors into this frame at angle 0
  Vec3 axis_in_link;            // Bullet joint axis in this frame (sign already follows body0 -> body1)
  Vec3 parent_com_to_pivot;     // in the parent frame
  Vec3 pivot_to_com;            // in this frame
};

/// A connected set of dynamic bodies (a character, or one loose body): one btMultiBody.
struct ModelGroup {
  int root_body = -1;           // the body nearest the group's centre of mass
  std::vector<ModelLink> links;
  std::vector<int> bodies;      // every body of the group, root first, then link order
};

/// Gene ranges of one controlled joint in internal units: [0] amplitude (rad),
/// [1] frequency (rad/s), [2] phase (rad).
using JointGeneRanges = std::array<GeneRange, 3>;

struct Model {
  std::vector<ModelBody> bodies;             // same order as Structure::bodies
  std::vector<ModelHinge> hinges;            // same order as Structure::hinges
  std::vector<ModelGroup> groups;
  std::vector<int> controlled_hinges;        // hinge index of each controlled joint (Task order)
  std::vector<JointGeneRanges> gene_ranges;  // per controlled joint
  GenomeLayout layout;                       // where each gene sits
  ControllerSettings controller;             // as given; the gait controller's settings
  GeneRange shared_frequency_range;          // gait: rad/s, the project's default frequency range
  std::vector<GeneRange> offset_ranges;      // gait, per controlled joint: radians (its limits)
  int balance_body = -1;                     // gait: the body the feedback reads, -1 = none
  std::vector<BalanceSignal> balance_signals;  // gait: what each gain multiplies
  double max_balance_gain = 0.0;             // gait: gains map onto [-max, max]
  std::vector<double> time_steps;            // seconds, each with its own sinusoids
  std::vector<double> time_step_starts;      // seconds from the start, one per time step
  double duration = 0.0;                     // seconds: sum of the time steps

  Scene scene;                               // as given (timing, ground, gravity, solver)
  int steps_per_control = 1;                 // physics steps per control interval
  double control_interval = 0.0;             // seconds: steps_per_control * physics_step
  Vec3 structure_offset;                     // EvolutionSettings::structure_position, added to bodies

  std::vector<int> com_bodies;               // bodies that make up "the COM": every character body
  Vec3 initial_com;                          // world, over com_bodies
  double total_mass = 0.0;                   // kg, over com_bodies
  std::vector<std::uint8_t> is_foot;         // per body: allowed to touch the ground (Task::foot_bodies)
  std::vector<int> leg_foot;                 // per controlled joint: the one foot below it, -1 if none or several
  std::vector<std::uint8_t> collision_excluded;  // bodies x bodies: never collide (joined or overlapping at start)

  /// Genome length (core/model/genome_layout.hpp).
  std::size_t genomeLength() const { return layout.length; }
  /// Index of the body with that name, if any.
  std::optional<int> findBody(const std::string& name) const;
  /// Index of the hinge with that name, if any.
  std::optional<int> findHinge(const std::string& name) const;
  /// Whether the two bodies are kept from colliding with each other.
  bool collisionExcluded(int a, int b) const {
    return collision_excluded[static_cast<std::size_t>(a) * bodies.size() + static_cast<std::size_t>(b)] != 0;
  }
};

}  // namespace gac::sim
