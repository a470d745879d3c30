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
  std::vector<sim::Model> robust_models;
  for (double step : project.scene.robust_steps) {
    Project at_step = project;
    at_step.scene.physics_step = step;
    at_step.scene.robust_steps.clear();
    auto robust = sim::compile(at_step);  // its warnings repeat the project's
    if (!robust) return ProblemResult::failure(robust.diagnostics());
    robust_models.push_back(std::move(robust).value());
  }
  std::shared_ptr<const AnimationProblem> problem(new AnimationProblem(
      std::move(model).value(), std::move(robust_models), std::move(plan).value(), std::move(start)));
  return ProblemResult(std::move(problem), diagnostics);
}

std::unique_ptr<ga::ProblemContext> AnimationProblem::makeContext() const {
  return std::make_unique<AnimationContext>(*this);
}

std::unique_ptr<sim::SimState> AnimationProblem::makeState() const { return makeState(model_); }

std::unique_ptr<sim::SimState> AnimationProblem::makeState(const sim::Model& model) const {
  auto state = std::make_unique<sim::SimState>(model);
  if (start_) {
    const Diagnostics problems = state->setStartState(start_->state, start_->file);
    if (problems.hasErrors()) throw std::runtime_error(problems.toString());  // checked in create()
  }
  return state;
}

AnimationEvaluation AnimationProblem::evaluate(std::span<const double> genome, sim::SimState& state,
                                               const EvaluationRequest& request) const {
  AnimationEvaluation evaluation = simulateAndValue(model_, genome, state, request);
  if (robust_models_.empty()) return evaluation;
  Valuation& valuation = evaluation.valuation;
  for (const sim::Model& model : robust_models_) {
    const auto robust_state = makeState(model);  // a fresh world: the same bits whatever came before
    const Valuation robust = simulateAndValue(model, genome, *robust_state, {}).valuation;
    valuation.fitness += robust.fitness;
    for (std::size_t i = 0; i < valuation.terms.size(); ++i) valuation.terms[i] += robust.terms[i];
  }
  const double steps = static_cast<double>(robust_models_.size() + 1);
  valuation.fitness /= steps;
  for (double& term : valuation.terms) term /= steps;
  return evaluation;
}

AnimationEvaluation AnimationProblem::simulateAndValue(const sim::Model& model, std::span<const double> genome,
                                                       sim::SimState& state, const EvaluationRequest& request) const {
  ValuationRun run(plan_);
  ValuationObserver observer(run);
  sim::SimOptions options;
  options.record_trajectory = request.record_trajectory;
  AnimationEvaluation evaluation;
  evaluation.simulation = sim::simulate(model, genome, state, options, &observer);
  PoseSample last;
  fillPoseSample(evaluation.simulation.final_frame, last);
  evaluation.valuation = run.finish(last, evaluation.simulation.blew_up);
  if (request.capture_final_state) evaluation.final_state = state.captureState();
  return evaluation;
}

}  // namespace gac::fitness
