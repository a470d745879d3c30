#include "core/evolution/trajectory_recorder.hpp"

namespace gac::evolution {

BestRecorder makeTrajectoryRecorder(std::shared_ptr<BestEvaluation> best) {
  return [best = std::move(best)](std::span<const double> genome) -> std::shared_ptr<const sim::Trajectory> {
    fitness::EvaluationRequest request;
    request.record_trajectory = true;
    const auto evaluation = best->of(genome, request);
    if (!evaluation->simulation.trajectory) return nullptr;
    return std::make_shared<const sim::Trajectory>(*evaluation->simulation.trajectory);
  };
}

}  // namespace gac::evolution
