#include "core/io/environment_state_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/sim/compile.hpp"
#include "core/sim/simulate.hpp"
#include "tests/core/sim/sim_test_models.hpp"

namespace gac::io {
namespace {

using ::testing::HasSubstr;

sim::EnvironmentState movedWalkerState() {
  static const sim::Model model = sim::compile(sim::test::walker()).value();
  sim::SimState state(model);
  sim::simulate(model, std::vector<double>(model.genomeLength(), 0.6), state);
  return state.captureState();
}

TEST(EnvironmentStateFile, RoundTripIsExact) {
  const sim::EnvironmentState state = movedWalkerState();
  const auto parsed = parseEnvironmentState(formatEnvironmentState(state), "s.json");
  ASSERT_TRUE(parsed.ok()) << parsed.diagnostics().toString();
  EXPECT_EQ(parsed.value(), state);
}

TEST(EnvironmentStateFile, SaveAndLoadThroughAFile) {
  const auto path = std::filesystem::temp_directory_path() / "gac_environment_state_test.json";
  const sim::EnvironmentState state = movedWalkerState();
  ASSERT_FALSE(saveEnvironmentState(path, state).hasErrors());
  const auto loaded = loadEnvironmentState(path);
  ASSERT_TRUE(loaded.ok()) << loaded.diagnostics().toString();
  EXPECT_EQ(loaded.value(), state);
  std::filesystem::remove(path);
  EXPECT_THAT(loadEnvironmentState(path).diagnostics().toString(), HasSubstr("gac_environment_state_test.json"));
}

TEST(EnvironmentStateFile, ProblemsNameFileLineAndEntry) {
  const std::string text = R"({
  "format": "gac-environment-state",
  "format_version": 1,
  "time": "soon",
  "bodies": [
    {"name": "torso", "com_position": [0, 1], "orientation": [0, 0, 0, 1],
     "linear_velocity": [0, 0, 0], "angular_velocity_rad_per_s": [0, 0, 0]}
  ],
  "joints": [{"name": "hip", "angle_rad": 0.5}]
}
)";
  const auto parsed = parseEnvironmentState(text, "state.json");
  ASSERT_FALSE(parsed.ok());
  const std::string errors = parsed.diagnostics().toString();
  EXPECT_THAT(errors, HasSubstr("state.json:4: /time: must be a finite number"));
  EXPECT_THAT(errors, HasSubstr("state.json:6: /bodies/0/com_position: must be a list of 3 numbers"));
  EXPECT_THAT(errors, HasSubstr("state.json:9: /joints/0: missing member \"velocity_rad_per_s\""));
}

TEST(EnvironmentStateFile, RejectsOtherFilesAndVersions) {
  EXPECT_THAT(parseEnvironmentState(R"({"format": "gac-trajectory", "format_version": 1})", "t.json")
                  .diagnostics()
                  .toString(),
              HasSubstr("t.json:1: /format: must be \"gac-environment-state\""));
  EXPECT_THAT(parseEnvironmentState("{\"format\": \"gac-environment-state\",\n\"format_version\": 9}", "v.json")
                  .diagnostics()
                  .toString(),
              HasSubstr("v.json:2: /format_version: version 9 is not supported"));
  EXPECT_THAT(parseEnvironmentState("[1, 2", "x.json").diagnostics().toString(), HasSubstr("x.json:1: not valid JSON"));
}

}  // namespace
}  // namespace gac::io
