#pragma once
// The animation as the genetic algorithm's Problem: a genome drives the simulated
// character (core/sim), the valuation (core/fitness/valuation.hpp) scores what it did.
// Each worker's context owns its own physics world. With the scene's robust steps the
// genome is simulated again at each of them and its fitness is the mean over all steps.

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/fitness/valuation.hpp"
#include "core/fitness/valuation_plan.hpp"
#include "core/ga/problem.hpp"
#include "core/model/project.hpp"
#include "core/sim/environment_state.hpp"
#include "core/sim/model.hpp"
#include "core/sim/sim_state.hpp"
#include "core/sim/simulate.hpp"
#include "core/util/diagnostics.hpp"

namespace gac::fitness {

/// What to keep of one evaluation besides its valuation.
struct EvaluationRequest {
  bool record_trajectory = false;    // at the scene's playback rate
  bool capture_final_state = false;  // for Save_environment_at_last_frame
};

/// One genome's animation and its valuation.
struct AnimationEvaluation {
  Valuation valuation;
  sim::SimResult simulation;                      // with the trajectory when requested
  std::optional<sim::EnvironmentState> final_state;  // when requested
};

/// A start state for every evaluation (thesis Load_environment), and the file it came from.
struct StartState {
  sim::EnvironmentState state;
  std::string file;
};

class AnimationProblem : public ga::Problem {
 public:
  /// Compiles `project` (physics and task) and checks `start` against it; every problem
  /// found comes back as a diagnostic.
  static Result<std::shared_ptr<const AnimationProblem>> create(const Project& project,
                                                                std::optional<StartState> start = std::nullopt);

  std::size_t dimension() const override { return model_.genomeLength(); }
  std::vector<std::string> termNames() const override { return plan_.term_names; }
  std::unique_ptr<ga::ProblemContext> makeContext() const override;

  /// A physics world for evaluate(), at this problem's start state.
  std::unique_ptr<sim::SimState> makeState() const;
  /// Simulates and values `genome` in `state` (made by makeState()); the same bits for the
  /// same genome whatever `state` did before. With robust steps the fitness and its terms
  /// are their means over the project's step and every robust step (each simulated in a
  /// world of its own); the rest (the simulation, final error, falls) is the project's step's,
  /// the animation a user sees.
  AnimationEvaluation evaluate(std::span<const double> genome, sim::SimState& state,
                               const EvaluationRequest& request = {}) const;

  const sim::Model& model() const { return model_; }
  const ValuationPlan& plan() const { return plan_; }

 private:
  AnimationProblem(sim::Model model, std::vector<sim::Model> robust_models, ValuationPlan plan,
                   std::optional<StartState> start)
      : model_(std::move(model)),
        robust_models_(std::move(robust_models)),
        plan_(std::move(plan)),
        start_(std::move(start)) {}

  std::unique_ptr<sim::SimState> makeState(const sim::Model& model) const;
  AnimationEvaluation simulateAndValue(const sim::Model& model, std::span<const double> genome, sim::SimState& state,
                                       const EvaluationRequest& request) const;

  sim::Model model_;
  std::vector<sim::Model> robust_models_;  // one per robust step of the scene
  ValuationPlan plan_;
  std::optional<StartState> start_;
};

}  // namespace gac::fitness
