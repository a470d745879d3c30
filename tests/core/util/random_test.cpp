#include "core/util/random.hpp"

#include <gtest/gtest.h>

#include <set>

namespace gac::ga {
namespace {

TEST(RandomStream, SameComponentsGiveSameDraws) {
  RandomStream a(7, 3, 11, RandomPurpose::Breeding);
  RandomStream b(7, 3, 11, RandomPurpose::Breeding);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.uniform01(), b.uniform01());
}

TEST(RandomStream, EveryComponentChangesTheStream) {
  const std::uint64_t base = deriveSeed(7, 3, 11, RandomPurpose::Breeding);
  std::set<std::uint64_t> seeds{base, deriveSeed(8, 3, 11, RandomPurpose::Breeding),
                                deriveSeed(7, 4, 11, RandomPurpose::Breeding),
                                deriveSeed(7, 3, 12, RandomPurpose::Breeding),
                                deriveSeed(7, 3, 11, RandomPurpose::Selection)};
  EXPECT_EQ(seeds.size(), 5U);
  // Swapping generation and individual must not collide either.
  EXPECT_NE(deriveSeed(1, 2, 3, RandomPurpose::Selection), deriveSeed(1, 3, 2, RandomPurpose::Selection));
}

TEST(RandomStream, Uniform01IsTheTop53BitsOfTheEngine) {
  RandomStream stream(1, 2, 3, RandomPurpose::RandomGenome);
  SplitMix64 engine(deriveSeed(1, 2, 3, RandomPurpose::RandomGenome));
  for (int i = 0; i < 10; ++i)
    EXPECT_EQ(stream.uniform01(), static_cast<double>(engine() >> 11) / 9007199254740992.0);
}

TEST(SplitMix64, MatchesTheReferenceSequence) {
  // The reference implementation (Vigna's splitmix64.c) seeded with 0.
  SplitMix64 engine(0);
  EXPECT_EQ(engine(), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(engine(), 0x6e789e6aa1b965f4ULL);
  EXPECT_EQ(engine(), 0x06c45d188009454fULL);
}

TEST(RandomStream, DrawsStayInRangeAndCoverIt) {
  RandomStream stream(42, 0, 0, RandomPurpose::Selection);
  double low = 1, high = 0;
  int counts[5] = {};
  for (int i = 0; i < 20000; ++i) {
    const double u = stream.uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    low = std::min(low, u);
    high = std::max(high, u);
    const auto index = stream.uniformIndex(5);
    ASSERT_LT(index, 5U);
    ++counts[index];
    const double v = stream.uniform(-0.1, 0.1);
    ASSERT_GE(v, -0.1);
    ASSERT_LT(v, 0.1);
  }
  EXPECT_LT(low, 0.001);
  EXPECT_GT(high, 0.999);
  for (int count : counts) EXPECT_NEAR(count, 4000, 300);
}

TEST(Mix64, KnownSplitmix64Values) {
  // splitmix64 from state 0: the first output is 0xe220a8397b1dcdaf.
  EXPECT_EQ(mix64(0), 0xe220a8397b1dcdafULL);
}

}  // namespace
}  // namespace gac::ga
