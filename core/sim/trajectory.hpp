#pragma once
// A recorded animation: frames at the scene's playback rate (the editor plays it, exports use it).

#include <string>
#include <vector>

#include "core/sim/sim_frame.hpp"

namespace gac::sim {

struct Trajectory {
  double rate = 60.0;                     // frames per second
  std::vector<std::string> body_names;    // SimFrame body order
  std::vector<std::string> joint_names;   // SimFrame joint order
  std::vector<SimFrame> frames;           // frame k at time k / rate (plus the last instant)
};

}  // namespace gac::sim
