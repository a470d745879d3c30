#include "core/evolution/trajectory_recorder.hpp"

namespace gac::evolution {

BestRecorder makeTrajectoryRecorder(std::shared_ptr<const fitness::AnimationProblem> problem) {
  std::shared_ptr<sim::SimState> state = problem->makeState();
  return [problem, state](std::span<const double> genome) -> std::shared_ptr<const sim::Trajectory> {
    fitness::EvaluationRequest request;
    request.record_trajectory = true;
    fitness::AnimationEvaluation evaluation = problem->evaluate(genome, *state, request);
    if (!evaluation.simulation.trajectory) return nullptr;
    return std::make_shared<const sim::Trajectory>(std::move(*evaluation.simulation.trajectory));
  };
}

}  // namespace gac::evolution
