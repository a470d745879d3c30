#include "core/evolution/farm_messages.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace gac::evolution {
namespace {

TEST(FarmMessages, EveryKindComesBackAsItWasSent) {
  const FarmSetup setup{"{\"format\": \"gac-project\"}", std::string("state\0with nul", 14), "/runs/start.cdb"};
  EXPECT_EQ(decodeSetup(encodeSetup(setup)), setup);
  const FarmSetup without_state{"{}", std::nullopt, ""};
  EXPECT_EQ(decodeSetup(encodeSetup(without_state)), without_state);

  const FarmReady ready{3, "rank 2 on host-b", {0.125, {1.0, -2.5}}};
  EXPECT_EQ(decodeReady(encodeReady(ready)), ready);

  const std::vector<double> genome{0.0, 0.1, 1.0, std::nextafter(0.5, 1.0)};
  EXPECT_EQ(decodeTask(encodeTask(7, genome)), (FarmTask{7, genome}));

  const FarmResult result{4, {std::numeric_limits<double>::infinity(), {}}};
  EXPECT_EQ(decodeResult(encodeResult(result)), result);

  const FarmFailure failure{FarmFailure::kSetupFailure, "rank 1 on b: project.gac.json:3: bad"};
  EXPECT_EQ(decodeFailure(encodeFailure(failure)), failure);
}

TEST(FarmMessages, NumbersKeepTheirBits) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const FarmResult decoded = decodeResult(encodeResult({0, {nan, {-0.0}}}));
  EXPECT_TRUE(std::isnan(decoded.result.fitness));
  EXPECT_TRUE(std::signbit(decoded.result.terms.at(0)));
}

TEST(FarmMessages, ATruncatedOrOverlongMessageIsRefused) {
  MessageBytes task = encodeTask(1, std::vector<double>{0.5, 0.5});
  MessageBytes truncated(task.begin(), task.end() - 1);
  EXPECT_THROW(decodeTask(truncated), std::runtime_error);
  MessageBytes overlong = task;
  overlong.push_back('x');
  EXPECT_THROW(decodeTask(overlong), std::runtime_error);
  EXPECT_THROW(decodeSetup(task), std::runtime_error);  // a task is no setup
  EXPECT_THROW(decodeResult({}), std::runtime_error);
}

// Two genomes out per remote thread keep its rank busy while the next one travels (docs/mpi.md,
// "Waiting without taking a core"): with one, a rank idles a round trip after each evaluation.
TEST(FarmMessages, RankZeroKeepsTwoGenomesOutPerThreadOfEveryOtherRank) {
  const std::vector<std::uint64_t> threads{3, 1, 2};  // rank 0's own threads are not remote
  EXPECT_EQ(remoteSlotRanks(threads), (std::vector<int>{1, 1, 2, 2, 2, 2}));
  EXPECT_TRUE(remoteSlotRanks(std::vector<std::uint64_t>{2}).empty());
}

}  // namespace
}  // namespace gac::evolution
