#include "core/util/rank_correlation.hpp"

#include <vector>

#include <gtest/gtest.h>

namespace gac {
namespace {

TEST(RankCorrelation, TiesShareTheMeanRank) {
  const std::vector<double> values{3.0, 1.0, 3.0, 2.0};
  EXPECT_EQ(averageRanks(values), (std::vector<double>{3.5, 1.0, 3.5, 2.0}));
}

TEST(RankCorrelation, SameOrderIsOneReverseIsMinusOne) {
  const std::vector<double> a{1.0, 2.0, 3.0, 4.0, 5.0};
  const std::vector<double> squares{1.0, 4.0, 9.0, 16.0, 25.0};  // monotone, not linear
  const std::vector<double> reversed{50.0, 40.0, 30.0, 20.0, 10.0};
  EXPECT_DOUBLE_EQ(spearmanCorrelation(a, squares), 1.0);
  EXPECT_DOUBLE_EQ(spearmanCorrelation(a, reversed), -1.0);
}

TEST(RankCorrelation, OneSwapOfFiveGivesTheTextbookValue) {
  // rho = 1 - 6 sum d^2 / (n (n^2 - 1)) = 1 - 6 * 2 / 120 = 0.9 without ties.
  const std::vector<double> a{1.0, 2.0, 3.0, 4.0, 5.0};
  const std::vector<double> b{1.0, 2.0, 4.0, 3.0, 5.0};
  EXPECT_NEAR(spearmanCorrelation(a, b), 0.9, 1e-12);
}

TEST(RankCorrelation, ConstantListHasNoOrder) {
  const std::vector<double> a{1.0, 2.0, 3.0};
  const std::vector<double> flat{7.0, 7.0, 7.0};
  EXPECT_EQ(spearmanCorrelation(a, flat), 0.0);
}

}  // namespace
}  // namespace gac
