#include "core/model/task.hpp"

#include <numeric>

namespace gac {

double Task::duration() const { return std::accumulate(time_steps.begin(), time_steps.end(), 0.0); }

}  // namespace gac
