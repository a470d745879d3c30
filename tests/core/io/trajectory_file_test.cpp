#include "core/io/trajectory_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/sim/compile.hpp"
#include "core/sim/simulate.hpp"
#include "tests/core/sim/sim_test_models.hpp"

namespace gac::io {
namespace {

TEST(TrajectoryFile, RoundTripKeepsPosesAnglesAndEnergies) {
  const sim::Model model = sim::compile(sim::test::walker()).value();
  sim::SimState state(model);
  sim::SimOptions options;
  options.record_trajectory = true;
  options.seconds = 0.5;
  const sim::SimResult result = sim::simulate(model, std::vector<double>(model.genomeLength(), 0.4), state, options);
  const sim::Trajectory& recorded = *result.trajectory;
  const auto parsed = parseTrajectory(formatTrajectory(recorded), "t.json");
  ASSERT_TRUE(parsed.ok()) << parsed.diagnostics().toString();
  const sim::Trajectory& back = parsed.value();
  EXPECT_EQ(back.rate, 60.0);
  EXPECT_EQ(back.body_names, recorded.body_names);
  EXPECT_EQ(back.joint_names, recorded.joint_names);
  ASSERT_EQ(back.frames.size(), 31u);
  for (std::size_t f = 0; f < back.frames.size(); ++f) {
    EXPECT_EQ(back.frames[f].time, recorded.frames[f].time);
    EXPECT_EQ(back.frames[f].positions, recorded.frames[f].positions);
    EXPECT_EQ(back.frames[f].orientations, recorded.frames[f].orientations);
    EXPECT_EQ(back.frames[f].kinetic_energy, recorded.frames[f].kinetic_energy);
    for (std::size_t j = 0; j < back.frames[f].joint_angles.size(); ++j)
      EXPECT_NEAR(back.frames[f].joint_angles[j], recorded.frames[f].joint_angles[j], 1e-12);
  }
}

TEST(TrajectoryFile, FramesMustMatchTheNameLists) {
  const std::string text = R"({"format": "gac-trajectory", "format_version": 1, "rate": 60,
 "bodies": ["a", "b"], "joints": [],
 "frames": [{"time": 0, "positions": [[0, 0, 0]], "orientations": [[0, 0, 0, 1], [0, 0, 0, 1]],
   "com": [0, 0, 0], "joint_angles_deg": [], "kinetic_energy": [0, 0], "total_kinetic_energy": 0}]})";
  EXPECT_THAT(parseTrajectory(text, "t.json").diagnostics().toString(),
              ::testing::HasSubstr("t.json:3: /frames/0/positions: must have one entry per body"));
}

}  // namespace
}  // namespace gac::io
