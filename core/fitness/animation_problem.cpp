#include "core/fitness/animation_problem.hpp"

#include <stdexcept>

#include "core/fitness/sim_frame_sample.hpp"
#include "core/sim/compile.hpp"

namespace gac::fitness {

namespace {

// Feeds every control tick of the simulation to the valuation; stops when it says so.
class ValuationObserver : public sim::SimObserver {
 public:
  explicit ValuationObserver(ValuationRun& run) : run_(run) {}
  bool onControlTick(const sim::SimFrame& frame) override {
    fillPoseSample(frame, sample_);
    return run_.observe(sample_);
  }

 private:
  ValuationRun& run_;
  PoseSample sample_;
};

class AnimationContext : public ga::ProblemContext {
 public:
  explicit AnimationContext(const AnimationProblem& problem) : problem_(problem), state_(problem.makeState()) {}
  ga::FitnessResult evaluate(std::span<const double> genome) override {
    AnimationEvaluation evaluation = problem_.evaluate(genome, *state_);
    return {evaluation.valuation.fitness, std::move(evaluation.valuation.terms)};
  }

 private:
  const AnimationProblem& problem_;
  std::unique_ptr<sim::SimState> state_;
};

}  // namespace

Result<std::shared_ptr<const AnimationProblem>> AnimationProblem::create(const Project& project,
                                                                         std::optional<StartState> start) {
  using ProblemResult = Result<std::shared_ptr<const AnimationProblem>>;
  auto model = sim::compile(project);
  if (!model) return ProblemResult::failure(model.diagnostics());
  Diagnostics diagnostics = model.diagnostics();
  std::vector<std::string> body_names;
  for (const auto& body : model->bodies) body_names.push_back(body.name);
  auto plan = ValuationPlan::compile(project.task, body_names);
  diagnostics.append(plan.diagnostics());
  if (start) diagnostics.append(sim::checkEnvironmentState(model.value(), start->state, start->file));
  if (diagnostics.hasErrors()) return ProblemResult::failure(diagnostics);
  std::shared_ptr<const AnimationProblem> problem(
      new AnimationProblem(std::move(model).value(), std::move(plan).value(), std::move(start)));
  return ProblemResult(std::move(problem), diagnostics);
}

std::unique_ptr<ga::ProblemContext> AnimationProblem::makeContext() const {
  return std::make_unique<AnimationContext>(*this);
}

std::unique_ptr<sim::SimState> AnimationProblem::makeState() const {
  auto state = std::make_unique<sim::SimState>(model_);
  if (start_) {
    const Diagnostics problems = state->setStartState(start_->state, start_->file);
    if (problems.hasErrors()) throw std::runtime_error(problems.toString());  // checked in create()
  }
  return state;
}

AnimationEvaluation AnimationProblem::evaluate(std::span<const double> genome, sim::SimState& state,
                                               const EvaluationRequest& request) const {
  ValuationRun run(plan_);
  ValuationObserver observer(run);
  sim::SimOptions options;
  options.record_trajectory = request.record_trajectory;
  AnimationEvaluation evaluation;
  evaluation.simulation = sim::simulate(model_, genome, state, options, &observer);
  PoseSample last;
  fillPoseSample(evaluation.simulation.final_frame, last);
  evaluation.valuation = run.finish(last, evaluation.simulation.blew_up);
  if (request.capture_final_state) evaluation.final_state = state.captureState();
  return evaluation;
}

}  // namespace gac::fitness
