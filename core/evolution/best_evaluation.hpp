#pragma once
// The best genome's own simulation, shared by everything a run does with a new best: the
// final error the good-solution stop looks at, the animation the editor plays and the run
// directory's result files. Each of them used to simulate the best again on the runner
// thread while the worker threads waited for the next generation; now a new best is
// simulated once and the others reuse that evaluation.

#include <memory>
#include <mutex>
#include <span>
#include <vector>

#include "core/fitness/animation_problem.hpp"

namespace gac::evolution {

class BestEvaluation {
 public:
  /// Evaluations of `problem`, each with at least `always` (e.g. the final state the run keeps).
  BestEvaluation(std::shared_ptr<const fitness::AnimationProblem> problem, fitness::EvaluationRequest always = {});

  /// `genome` simulated with `request` (and `always`): the kept evaluation when it is the last
  /// genome asked for and holds what `request` asks for, else a new simulation that is kept.
  std::shared_ptr<const fitness::AnimationEvaluation> of(std::span<const double> genome,
                                                         const fitness::EvaluationRequest& request = {});
  /// How many simulations of() has run (for the tests).
  int simulations() const;

 private:
  std::shared_ptr<const fitness::AnimationProblem> problem_;
  fitness::EvaluationRequest always_;
  mutable std::mutex mutex_;  // the hooks of a run call it on one thread, but nothing here needs that
  std::unique_ptr<sim::SimState> state_;
  std::vector<double> genome_;
  fitness::EvaluationRequest held_;  // what kept_ was simulated with
  std::shared_ptr<const fitness::AnimationEvaluation> kept_;
  int simulations_ = 0;
};

}  // namespace gac::evolution
