// Enum names: each value's name reads back as that value, and the lists in messages name
// every value in order.

#include <gtest/gtest.h>

#include <string>

#include "core/model/enum_names.hpp"

namespace gac {
namespace {

TEST(EnumNames, EveryBalanceSignalNameReadsBackAndIsListed) {
  std::string listed;
  for (std::size_t index = 0; index < kBalanceSignalCount; ++index) {
    const auto signal = static_cast<BalanceSignal>(index);
    const std::string name(toString(signal));
    ASSERT_NE(name, "?") << index;
    EXPECT_EQ(parseBalanceSignal(name), signal) << name;
    listed += (listed.empty() ? "" : ", ") + name;
  }
  EXPECT_EQ(balanceSignalNames(), listed);
  EXPECT_EQ(parseBalanceSignal("lateral_error"), BalanceSignal::LateralError);
  EXPECT_FALSE(parseBalanceSignal("yaw").has_value());
}

TEST(EnumNames, ListsJoinTheirTablesInOrder) {
  EXPECT_EQ(bodyShapeNames(), "box, sphere");
  EXPECT_EQ(crossoverMethodNames(), "linear, blend, fitness-proportioned");
  EXPECT_EQ(optimiserKindNames(), "ga, cmaes");
  EXPECT_EQ(controllerKindNames(), "thesis, gait");
}

}  // namespace
}  // namespace gac
