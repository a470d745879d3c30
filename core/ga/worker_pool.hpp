#pragma once
// Parallel batch evaluation: N workers, each with its own ProblemContext made once and
// reused. Every genome's result is stored at its own index, so results never depend on the
// number of threads or on which worker evaluated what.

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <memory>
#include <mutex>
#include <span>
#include <thread>
#include <vector>

#include "core/ga/problem.hpp"

namespace gac::ga {

class WorkerPool {
 public:
  /// A pool of thread_count workers (0 = every core). The calling thread is one of them,
  /// so a pool of 1 starts no thread.
  WorkerPool(const Problem& problem, int thread_count);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  /// Evaluates every genome; results[i] belongs to genomes[i]. Blocks until all are done;
  /// rethrows the first exception an evaluation threw (after the batch has finished).
  std::vector<FitnessResult> evaluate(std::span<const std::vector<double>* const> genomes);

  /// Number of workers (including the calling thread).
  std::size_t size() const { return contexts_.size(); }

 private:
  void workerLoop(std::size_t worker);
  void evaluateClaimed(std::size_t worker);

  std::vector<std::unique_ptr<ProblemContext>> contexts_;
  std::vector<std::thread> threads_;

  std::mutex mutex_;
  std::condition_variable work_ready_;
  std::condition_variable work_done_;
  std::span<const std::vector<double>* const> batch_;  // guarded by mutex_ while set
  std::vector<FitnessResult>* results_ = nullptr;
  std::size_t next_index_ = 0;        // next genome to claim, guarded by mutex_
  std::size_t busy_workers_ = 0;      // helper threads still working on the batch
  std::size_t batch_number_ = 0;      // increments per batch so helpers see new work
  std::exception_ptr first_error_;
  bool shutting_down_ = false;
};

}  // namespace gac::ga
