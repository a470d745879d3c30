#include "editor/evolution/preview_simulator.hpp"

#include "core/evolution/thread_priority.hpp"

namespace gac::editor {

PreviewSimulator::PreviewSimulator(std::shared_ptr<const fitness::AnimationProblem> problem, int nice_increment)
    : problem_(std::move(problem)), thread_([this, nice_increment] { threadMain(nice_increment); }) {}

PreviewSimulator::~PreviewSimulator() {
  {
    std::lock_guard lock(mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

std::uint64_t PreviewSimulator::request(std::vector<double> genome) {
  std::uint64_t number = 0;
  {
    std::lock_guard lock(mutex_);
    pending_ = std::move(genome);
    number = pending_request_ = ++last_request_;
  }
  wake_.notify_all();
  return number;
}

std::optional<PreviewResult> PreviewSimulator::takeResult() {
  std::lock_guard lock(mutex_);
  return std::exchange(result_, std::nullopt);
}

bool PreviewSimulator::busy() const {
  std::lock_guard lock(mutex_);
  return working_ || pending_.has_value();
}

void PreviewSimulator::threadMain(int nice_increment) {
  if (nice_increment > 0) evolution::lowerCurrentThreadPriority(nice_increment);
  std::unique_ptr<sim::SimState> state = problem_->makeState();
  fitness::EvaluationRequest recording;
  recording.record_trajectory = true;
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait(lock, [&] { return quit_ || pending_.has_value(); });
    if (quit_) return;
    PreviewResult result;
    result.request = pending_request_;
    result.genome = std::move(*pending_);
    pending_.reset();
    working_ = true;
    lock.unlock();
    fitness::AnimationEvaluation evaluation = problem_->evaluate(result.genome, *state, recording);
    result.result.fitness = evaluation.valuation.fitness;
    result.result.terms = evaluation.valuation.terms;
    if (evaluation.simulation.trajectory)
      result.trajectory = std::make_shared<const sim::Trajectory>(std::move(*evaluation.simulation.trajectory));
    lock.lock();
    working_ = false;
    result_ = std::move(result);
  }
}

}  // namespace gac::editor
