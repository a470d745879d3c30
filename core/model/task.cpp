#include "core/model/task.hpp"

#include <numeric>

#include "core/model/genome_layout.hpp"

namespace gac {

double Task::duration() const { return std::accumulate(time_steps.begin(), time_steps.end(), 0.0); }

std::size_t Task::genomeLength() const { return genomeLayout(*this).length; }

}  // namespace gac
