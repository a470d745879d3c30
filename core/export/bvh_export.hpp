#pragma once
// An animation as BVH (Biovision Hierarchy) motion capture: the character's joint tree
// (its multibody: ModelGroup / ModelLink) as the HIERARCHY, the start pose (first frame)
// as the rest pose, and one MOTION line per frame at the trajectory's rate.
//
// Joints are named after the bodies they move. Each joint's origin is the point it turns
// about: the root body's frame origin for the root (6 channels: Xposition Yposition
// Zposition Zrotation Xrotation Yrotation), the hinge's pivot for a body hung on a hinge
// (3 rotation channels), the body's frame origin for a body welded by a fixed joint (no
// channels: it does not rotate relative to its parent). A leaf's End Site is its body's
// frame origin. Rotations are each body's turn from the start pose; see docs/export.md.

#include <filesystem>
#include <string>
#include <vector>

#include "core/model/structure.hpp"
#include "core/sim/model.hpp"
#include "core/sim/trajectory.hpp"
#include "core/util/diagnostics.hpp"

namespace gac::exports {

struct BvhOptions {
  double unit_scale = 1.0;  // multiplies offsets and root positions
};

struct BvhFile {
  std::string text;
  int frames = 0;                       // MOTION frames written
  std::vector<std::string> left_out;    // dynamic bodies outside the character's tree (a ball)
};

/// The BVH of the character: the dynamic body tree with the most bodies (the first on ties).
/// The evenly spaced frames are written (evenlySpacedFrames(): not an extra last instant).
BvhFile formatBvh(const Structure& structure, const sim::Model& model, const sim::Trajectory& trajectory,
                  const BvhOptions& options = {});

/// Writes formatBvh() to `path` atomically; bodies left out come back as warnings.
Diagnostics writeBvh(const std::filesystem::path& path, const Structure& structure, const sim::Model& model,
                     const sim::Trajectory& trajectory, const BvhOptions& options = {});

}  // namespace gac::exports
