#include "editor/debug/real_time_steps.hpp"

#include <algorithm>

namespace gac::editor {

int RealTimeSteps::advance(double seconds) {
  remainder_ = std::min(remainder_ + std::max(seconds, 0.0), kMaxAdvance);
  int steps = 0;
  while (remainder_ >= step_ * (1.0 - 1e-9)) {  // a remainder a rounding error short of a step is one
    remainder_ -= step_;
    ++steps;
  }
  return steps;
}

}  // namespace gac::editor
