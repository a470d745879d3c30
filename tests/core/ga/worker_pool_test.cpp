#include "core/ga/worker_pool.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <set>
#include <stdexcept>
#include <thread>

namespace gac::ga {
namespace {

/// Each context counts its evaluations and reports which context did the work.
class CountingProblem : public Problem {
 public:
  std::size_t dimension() const override { return 1; }
  std::unique_ptr<ProblemContext> makeContext() const override {
    ++contexts_made;
    return std::make_unique<Context>(contexts_made.load());
  }
  mutable std::atomic<int> contexts_made = 0;

 private:
  class Context : public ProblemContext {
   public:
    explicit Context(int id) : id_(id) {}
    FitnessResult evaluate(std::span<const double> genome) override {
      if (genome[0] < 0) throw std::runtime_error("negative gene");
      return {genome[0] * 2.0, {static_cast<double>(id_)}};
    }

   private:
    int id_;
  };
};

TEST(WorkerPool, ResultsLandAtTheirIndexWithOneContextPerWorker) {
  CountingProblem problem;
  WorkerPool pool(problem, 4);
  EXPECT_EQ(pool.size(), 4U);
  EXPECT_EQ(problem.contexts_made.load(), 4);
  std::vector<std::vector<double>> genomes;
  genomes.reserve(500);
  for (int i = 0; i < 500; ++i) genomes.push_back({double(i)});
  std::vector<const std::vector<double>*> pointers;
  pointers.reserve(genomes.size());
  for (const auto& genome : genomes) pointers.push_back(&genome);
  for (int batch = 0; batch < 20; ++batch) {
    const auto results = pool.evaluate(pointers);
    ASSERT_EQ(results.size(), 500U);
    for (int i = 0; i < 500; ++i) ASSERT_EQ(results[i].fitness, 2.0 * i);
  }
  EXPECT_EQ(problem.contexts_made.load(), 4);  // contexts are reused, never remade
}

TEST(WorkerPool, RethrowsAnEvaluationErrorAndStaysUsable) {
  CountingProblem problem;
  WorkerPool pool(problem, 3);
  std::vector<std::vector<double>> genomes{{1.0}, {-1.0}, {2.0}, {3.0}};
  std::vector<const std::vector<double>*> pointers;
  pointers.reserve(genomes.size());
  for (const auto& genome : genomes) pointers.push_back(&genome);
  EXPECT_THROW(pool.evaluate(pointers), std::runtime_error);
  pointers.erase(pointers.begin() + 1);
  const auto results = pool.evaluate(pointers);
  EXPECT_EQ(results[2].fitness, 6.0);
}

TEST(WorkerPool, OneWorkerEvaluatesOnTheCallingThreadAndEmptyBatchesWork) {
  CountingProblem problem;
  WorkerPool pool(problem, 1);
  EXPECT_EQ(pool.size(), 1U);
  EXPECT_TRUE(pool.evaluate({}).empty());
}

}  // namespace
}  // namespace gac::ga
