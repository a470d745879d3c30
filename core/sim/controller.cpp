#include "core/sim/controller.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace gac::sim {

std::vector<Sinusoid> decodeGenome(const Model& model, std::span<const double> genome) {
  if (genome.size() != model.genomeLength())
    throw std::invalid_argument("genome has " + std::to_string(genome.size()) + " genes, the model needs " +
                                std::to_string(model.genomeLength()));
  const std::size_t joints = model.controlled_hinges.size();
  std::vector<Sinusoid> sinusoids(joints * model.time_steps.size());
  for (std::size_t step = 0; step < model.time_steps.size(); ++step)
    for (std::size_t joint = 0; joint < joints; ++joint) {
      const JointGeneRanges& ranges = model.gene_ranges[joint];
      double values[3];
      for (std::size_t k = 0; k < 3; ++k) {
        const double gene = std::clamp(genome[geneIndex(step, joint, k, joints)], 0.0, 1.0);
        values[k] = ranges[k].min + gene * (ranges[k].max - ranges[k].min);
      }
      sinusoids[step * joints + joint] = Sinusoid{values[0], values[1], values[2]};
    }
  return sinusoids;
}

double motorTargetVelocity(const Sinusoid& s, double t, double dt) {
  return s.amplitude * (std::sin(s.frequency * (t + dt) + s.phase) - std::sin(s.frequency * t + s.phase)) / dt;
}

double sinusoidDisplacement(const Sinusoid& s, double t) {
  return s.amplitude * (std::sin(s.frequency * t + s.phase) - std::sin(s.phase));
}

std::size_t timeStepAt(const Model& model, double t) {
  const auto& starts = model.time_step_starts;
  const auto after = std::upper_bound(starts.begin(), starts.end(), t);
  return after == starts.begin() ? 0 : static_cast<std::size_t>(after - starts.begin()) - 1;
}

}  // namespace gac::sim
