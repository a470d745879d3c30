#pragma once
// An animation as glTF 2.0 (`.gltf` with the buffer embedded, or binary `.glb`), written
// with tinygltf: one node per body with its box or UV-sphere mesh and a material in the
// body's colour, the ground as an optional plane, and one animation with a translation and
// a rotation channel per moving body. Y up, +Z forward, positions times the unit scale.
// Each body node's extras hold its joint to its parent in the body tree (docs/export.md).

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/model/structure.hpp"
#include "core/sim/model.hpp"
#include "core/sim/trajectory.hpp"
#include "core/util/diagnostics.hpp"

namespace gac::exports {

struct GltfOptions {
  bool binary = false;       // .glb instead of .gltf
  bool ground = true;        // a ground plane (when the scene has a ground)
  double unit_scale = 1.0;   // multiplies every length (positions and shape sizes)
  std::string name = "animation";  // the animation's name
};

/// The file's bytes. `structure` is the project's (body colours), `model` its compiled form.
std::string formatGltf(const Structure& structure, const sim::Model& model, const sim::Trajectory& trajectory,
                       const GltfOptions& options);

/// Writes formatGltf() to `path` atomically.
Diagnostics writeGltf(const std::filesystem::path& path, const Structure& structure, const sim::Model& model,
                      const sim::Trajectory& trajectory, const GltfOptions& options);

}  // namespace gac::exports
