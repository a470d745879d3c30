// The same genome gives the same bits in a fresh or reused SimState and in several threads.

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <thread>
#include <vector>

#include "core/sim/compile.hpp"
#include "core/sim/simulate.hpp"
#include "tests/core/sim/sim_test_models.hpp"

namespace gac::sim {
namespace {

std::vector<double> randomGenome(std::size_t length, std::uint64_t seed) {
  std::mt19937_64 engine(seed);
  std::vector<double> genome(length);
  for (double& gene : genome) gene = static_cast<double>(engine() >> 11) * 0x1.0p-53;
  return genome;
}

class Determinism : public ::testing::Test {
 protected:
  void SetUp() override {
    auto compiled = compile(test::walker());
    ASSERT_TRUE(compiled.ok()) << compiled.diagnostics().toString();
    model = std::move(compiled).value();
  }
  std::uint64_t run(SimState& state, std::uint64_t seed) {
    simulate(model, randomGenome(model.genomeLength(), seed), state);
    return state.stateHash();
  }
  Model model;
};

TEST_F(Determinism, FreshAndReusedStatesGiveTheSameBits) {
  SimState reused(model);
  const std::uint64_t first = run(reused, 7);
  run(reused, 8);  // something else in between
  EXPECT_EQ(run(reused, 7), first);
  SimState fresh(model);
  EXPECT_EQ(run(fresh, 7), first);
  EXPECT_NE(run(fresh, 8), first);
}

TEST_F(Determinism, ThreadsGiveTheSameBitsAsOneThread) {
  SimState alone(model);
  std::vector<std::uint64_t> expected;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) expected.push_back(run(alone, seed));
  std::vector<std::uint64_t> got(expected.size());
  std::vector<std::thread> threads;
  threads.reserve(2);
  for (int t = 0; t < 2; ++t)
    threads.emplace_back([&, t] {
      SimState mine(model);
      // Each thread runs the genomes in a different order.
      for (int k = 0; k < 4; ++k) {
        const int index = t == 0 ? k : 3 - k;
        const std::uint64_t hash = run(mine, static_cast<std::uint64_t>(index) + 1);
        if (t == 0) got[index] = hash;
        else EXPECT_EQ(hash, expected[index]) << "thread 1, genome " << index;
      }
    });
  for (auto& thread : threads) thread.join();
  EXPECT_EQ(got, expected);
}

TEST_F(Determinism, FinalFrameMatchesTheStateAndHasNoNaN) {
  SimState state(model);
  const SimResult result = simulate(model, randomGenome(model.genomeLength(), 3), state);
  EXPECT_FALSE(result.blew_up) << result.blow_up_reason;
  EXPECT_EQ(result.steps, 480);
  EXPECT_NEAR(result.final_frame.time, 2.0, 1e-12);
  for (const Vec3& p : result.final_frame.positions) EXPECT_TRUE(std::isfinite(p.x + p.y + p.z));
  EXPECT_GT(result.final_frame.total_kinetic_energy, 0.0);
}

}  // namespace
}  // namespace gac::sim
