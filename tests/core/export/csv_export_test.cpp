#include "core/export/csv_export.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "core/util/number_format.hpp"
#include "core/util/vec_math.hpp"
#include "tests/core/export/export_test_helpers.hpp"
#include "tests/core/sim/sim_test_models.hpp"

namespace gac::exports {
namespace {

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) out.push_back(cell);
  return out;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) out.push_back(line);
  return out;
}

TEST(CsvExport, OneRowPerFrameWithEveryAngleAndPose) {
  const auto animation = test::recordProject(sim::test::walker(), 7, {30.0, 1.0});
  const sim::Model& model = animation.model();
  const sim::Trajectory& trajectory = animation.trajectory();
  const std::vector<std::string> rows = lines(formatAnimationCsv(model, trajectory));
  ASSERT_EQ(rows.size(), trajectory.frames.size() + 1);
  const std::vector<std::string> header = cells(rows[0]);
  ASSERT_EQ(header.size(), 1 + model.hinges.size() + 7 * model.bodies.size() + 3);
  EXPECT_EQ(header[0], "time");
  EXPECT_EQ(header[1], "left_hip_deg");
  EXPECT_EQ(header[1 + model.hinges.size()], "torso_x");
  EXPECT_EQ(header[1 + model.hinges.size() + 6], "torso_qw");
  EXPECT_EQ(header.back(), "com_z");
  for (std::size_t f = 0; f < trajectory.frames.size(); ++f) {
    const std::vector<std::string> row = cells(rows[f + 1]);
    ASSERT_EQ(row.size(), header.size());
    const sim::SimFrame& frame = trajectory.frames[f];
    // Every number reads back exactly.
    EXPECT_EQ(*parseNumber(row[0]), frame.time);
    for (std::size_t h = 0; h < model.hinges.size(); ++h)
      EXPECT_EQ(*parseNumber(row[1 + h]), degrees(frame.joint_angles[h]));
    for (std::size_t b = 0; b < model.bodies.size(); ++b) {
      const std::size_t at = 1 + model.hinges.size() + 7 * b;
      EXPECT_EQ(*parseNumber(row[at]), frame.positions[b].x);
      EXPECT_EQ(*parseNumber(row[at + 1]), frame.positions[b].y);
      EXPECT_EQ(*parseNumber(row[at + 2]), frame.positions[b].z);
      EXPECT_EQ(*parseNumber(row[at + 6]), frame.orientations[b].w);
    }
  }
  // The knees bend during the animation (the angle column is not constant).
  EXPECT_NE(cells(rows[1])[2], cells(rows.back())[2]);
}

TEST(CsvExport, UnitScaleMultipliesPositionsOnly) {
  const auto animation = test::recordProject(sim::test::twoBodyHinge(), 2, {10.0, 0.5});
  const std::vector<std::string> one = lines(formatAnimationCsv(animation.model(), animation.trajectory(), 1.0));
  const std::vector<std::string> hundred = lines(formatAnimationCsv(animation.model(), animation.trajectory(), 100.0));
  const std::vector<std::string> a = cells(one.back());
  const std::vector<std::string> b = cells(hundred.back());
  EXPECT_EQ(a[1], b[1]);                                           // the hinge angle
  EXPECT_NEAR(*parseNumber(b[2]), 100.0 * *parseNumber(a[2]), 1e-9);  // left_x
  EXPECT_EQ(a[5], b[5]);                                           // left_qx
}

TEST(CsvExport, NamesWithCommasAreQuoted) {
  Project project = sim::test::twoBodyHinge();
  project.structure.bodies[0].name = "left, upper";
  project.structure.hinges[0].body0 = "left, upper";
  const auto animation = test::recordProject(project, 1, {10.0, 0.2});
  const std::string text = formatAnimationCsv(animation.model(), animation.trajectory());
  EXPECT_NE(text.find(",\"left, upper_x\","), std::string::npos);
}

}  // namespace
}  // namespace gac::exports
