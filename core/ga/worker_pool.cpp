#include "core/ga/worker_pool.hpp"

#include <algorithm>

namespace gac::ga {

WorkerPool::WorkerPool(const Problem& problem, int thread_count) {
  std::size_t count = thread_count > 0 ? static_cast<std::size_t>(thread_count)
                                       : std::max(1U, std::thread::hardware_concurrency());
  contexts_.reserve(count);
  for (std::size_t i = 0; i < count; ++i) contexts_.push_back(problem.makeContext());
  threads_.reserve(count - 1);
  for (std::size_t worker = 1; worker < count; ++worker)
    threads_.emplace_back([this, worker] { workerLoop(worker); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard lock(mutex_);
    shutting_down_ = true;
  }
  work_ready_.notify_all();
  for (std::thread& thread : threads_) thread.join();
}

std::vector<FitnessResult> WorkerPool::evaluate(
    std::span<const std::vector<double>* const> genomes) {
  std::vector<FitnessResult> results(genomes.size());
  {
    std::lock_guard lock(mutex_);
    batch_ = genomes;
    results_ = &results;
    next_index_ = 0;
    busy_workers_ = threads_.size();
    first_error_ = nullptr;
    ++batch_number_;
  }
  work_ready_.notify_all();
  evaluateClaimed(0);
  std::unique_lock lock(mutex_);
  work_done_.wait(lock, [this] { return busy_workers_ == 0; });
  batch_ = {};
  results_ = nullptr;
  if (first_error_) std::rethrow_exception(first_error_);
  return results;
}

void WorkerPool::workerLoop(std::size_t worker) {
  std::size_t seen_batch = 0;
  for (;;) {
    {
      std::unique_lock lock(mutex_);
      work_ready_.wait(lock, [&] { return shutting_down_ || batch_number_ != seen_batch; });
      if (shutting_down_) return;
      seen_batch = batch_number_;
    }
    evaluateClaimed(worker);
    {
      std::lock_guard lock(mutex_);
      --busy_workers_;
    }
    work_done_.notify_one();
  }
}

void WorkerPool::evaluateClaimed(std::size_t worker) {
  ProblemContext& context = *contexts_[worker];
  for (;;) {
    std::size_t index;
    const std::vector<double>* genome;
    {
      std::lock_guard lock(mutex_);
      if (next_index_ >= batch_.size()) return;
      index = next_index_++;
      genome = batch_[index];
    }
    try {
      FitnessResult result = context.evaluate(*genome);
      std::lock_guard lock(mutex_);
      (*results_)[index] = std::move(result);
    } catch (...) {
      std::lock_guard lock(mutex_);
      if (!first_error_) first_error_ = std::current_exception();
    }
  }
}

}  // namespace gac::ga
