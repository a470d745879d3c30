#pragma once
// Everything a user edits and a file stores (the first of the three data tiers).

#include <string>

#include "core/model/evolution_settings.hpp"
#include "core/model/scene.hpp"
#include "core/model/structure.hpp"
#include "core/model/task.hpp"

namespace gac {

/// The editor's view of the document, stored with it.
struct EditorView {
  Vec3 orbit_target{0.0, 2.0, 0.0};
  double orbit_distance = 20.0;
  double orbit_yaw_deg = 45.0;
  double orbit_pitch_deg = 20.0;
  friend bool operator==(const EditorView&, const EditorView&) = default;
};

struct Project {
  std::string name;
  Structure structure;
  Task task;
  EvolutionSettings evolution;
  Scene scene;
  EditorView view;
  friend bool operator==(const Project&, const Project&) = default;
};

}  // namespace gac
