#include "core/util/diagnostics.hpp"

#include <gtest/gtest.h>

namespace gac {
namespace {

TEST(Diagnostics, FormatsFileLineElementMessage) {
  Diagnostics diagnostics;
  diagnostics.error({"Structure.xml", 12, "Body"}, "mass must be positive, got -1");
  diagnostics.warning({"Phenotype.xml", 3, "Colour"}, "unknown element");
  ASSERT_EQ(diagnostics.items().size(), 2u);
  EXPECT_EQ(diagnostics.items()[0].toString(), "Structure.xml:12: Body: mass must be positive, got -1");
  EXPECT_EQ(diagnostics.items()[1].toString(), "Phenotype.xml:3: Colour: warning: unknown element");
  EXPECT_EQ(diagnostics.errorCount(), 1u);
  EXPECT_TRUE(diagnostics.hasErrors());
}

TEST(Result, HoldsValueOrDiagnostics) {
  Result<int> good(7);
  EXPECT_TRUE(good.ok());
  EXPECT_EQ(good.value(), 7);
  Diagnostics problems;
  problems.error({"a.json", 1, "/x"}, "bad");
  auto bad = Result<int>::failure(problems);
  EXPECT_FALSE(bad.ok());
  EXPECT_EQ(bad.diagnostics().errorCount(), 1u);
}

}  // namespace
}  // namespace gac
