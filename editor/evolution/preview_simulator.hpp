#pragma once
// Re-simulates one genome at a time on its own thread (with its own physics world), so that
// the editor can play a clicked population row or a tweaked genome without the UI thread
// ever running physics. The newest request wins: older ones not yet started are dropped.

#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "core/fitness/animation_problem.hpp"
#include "core/ga/problem.hpp"
#include "core/sim/trajectory.hpp"

namespace gac::editor {

/// One finished preview: the genome, its valuation and its recorded animation.
struct PreviewResult {
  std::uint64_t request = 0;                        // the number request() returned
  std::vector<double> genome;                       // every gene in [0,1]
  ga::FitnessResult result;
  std::shared_ptr<const sim::Trajectory> trajectory;  // null if the simulation recorded none
};

class PreviewSimulator {
 public:
  /// A worker for `problem`, `nice_increment` nicer than the thread that makes it.
  PreviewSimulator(std::shared_ptr<const fitness::AnimationProblem> problem, int nice_increment);
  /// Finishes the simulation in progress (if any) and joins the worker.
  ~PreviewSimulator();
  PreviewSimulator(const PreviewSimulator&) = delete;
  PreviewSimulator& operator=(const PreviewSimulator&) = delete;

  /// Asks for `genome` to be simulated; returns the request's number (never blocks).
  std::uint64_t request(std::vector<double> genome);
  /// The newest finished preview not taken yet, if any (never blocks on a simulation).
  std::optional<PreviewResult> takeResult();
  /// True while a request is queued or being simulated.
  bool busy() const;

 private:
  void threadMain(int nice_increment);

  std::shared_ptr<const fitness::AnimationProblem> problem_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<std::vector<double>> pending_;
  std::uint64_t pending_request_ = 0;
  std::uint64_t last_request_ = 0;
  bool working_ = false;
  bool quit_ = false;
  std::optional<PreviewResult> result_;
  std::thread thread_;  // last: starts once everything above exists
};

}  // namespace gac::editor
