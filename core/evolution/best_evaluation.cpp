#include "core/evolution/best_evaluation.hpp"

#include <algorithm>

namespace gac::evolution {

BestEvaluation::BestEvaluation(std::shared_ptr<const fitness::AnimationProblem> problem,
                               fitness::EvaluationRequest always)
    : problem_(std::move(problem)), always_(always), state_(problem_->makeState()) {}

std::shared_ptr<const fitness::AnimationEvaluation> BestEvaluation::of(std::span<const double> genome,
                                                                       const fitness::EvaluationRequest& request) {
  std::lock_guard lock(mutex_);
  const bool holds = (held_.record_trajectory || !request.record_trajectory) &&
                     (held_.capture_final_state || !request.capture_final_state);
  if (kept_ && holds && std::equal(genome.begin(), genome.end(), genome_.begin(), genome_.end())) return kept_;
  fitness::EvaluationRequest wanted = always_;
  wanted.record_trajectory = wanted.record_trajectory || request.record_trajectory;
  wanted.capture_final_state = wanted.capture_final_state || request.capture_final_state;
  kept_ = std::make_shared<const fitness::AnimationEvaluation>(problem_->evaluate(genome, *state_, wanted));
  genome_.assign(genome.begin(), genome.end());
  held_ = wanted;
  ++simulations_;
  return kept_;
}

int BestEvaluation::simulations() const {
  std::lock_guard lock(mutex_);
  return simulations_;
}

}  // namespace gac::evolution
