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
  sim::simulate(model, std::vector<double>(model.genomeLength(), 0.7), state);
  return state.captureState();
}

TEST(EnvironmentStateFile, RoundTripIsExact) {
  const sim::EnvironmentState state = movedWalkerState();
  ASSERT_FALSE(state.contacts.empty()) << "the walker stands on the ground: its contacts are in the file";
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

// One contact point as the file writes it (on one line), with its lifetime as given.
std::string pointText(const std::string& lifetime = "3") {
  return R"({"local_point_a": [0, 0, 0], "local_point_b": [0, 0, 0], "world_point_a": [0, 0, 0], )"
         R"("world_point_b": [0, 0, 0], "normal_on_b": [0, 1, 0], "distance": -0.001, "friction": 0.8, )"
         R"("rolling_friction": 0, "spinning_friction": 0, "restitution": 0, "part_a": -1, "part_b": -1, )"
         R"("index_a": -1, "index_b": -1, "flags": 0, "applied_impulse": 0.5, "previous_rhs": 0, )"
         R"("lateral_impulses": [0, 0], "contact_motions": [0, 0], "contact_cfm": 0, "contact_erp": 0, )"
         R"("friction_cfm": 0, "lifetime_steps": )" + lifetime +
         R"(, "lateral_direction_1": [1, 0, 0], "lateral_direction_2": [0, 0, 1]})";
}

TEST(EnvironmentStateFile, ContactProblemsNameFileLineAndEntry) {
  const std::string text = "{\n\"format\": \"gac-environment-state\",\n\"format_version\": 2,\n\"time\": 1,\n"
                           "\"bodies\": [],\n\"joints\": [],\n\"contacts\": [\n"
                           "{\"body_a\": 7, \"body_b\": null, \"points\": [" + pointText() + "]},\n"
                           "{\"body_a\": \"foot\", \"body_b\": null, \"points\": []},\n"
                           "{\"body_a\": \"foot\", \"body_b\": \"\", \"points\": [" + pointText("2.5") + "]}\n"
                           "]}\n";
  const auto parsed = parseEnvironmentState(text, "contacts.json");
  ASSERT_FALSE(parsed.ok());
  const std::string errors = parsed.diagnostics().toString();
  EXPECT_THAT(errors, HasSubstr("contacts.json:8: /contacts/0/body_a: must be a string"));
  EXPECT_THAT(errors, HasSubstr("contacts.json:9: /contacts/1/points: must be a list of 1 to 4 points"));
  EXPECT_THAT(errors, HasSubstr("contacts.json:10: /contacts/2/body_b: must be a body name, or null for the ground"));
  EXPECT_THAT(errors, HasSubstr("contacts.json:10: /contacts/2/points/0/lifetime_steps: must be a whole number"));
}

TEST(EnvironmentStateFile, Version1FilesLoadWithoutContacts) {
  sim::EnvironmentState state = movedWalkerState();
  std::string text = formatEnvironmentState(state);
  text.replace(text.find("\"format_version\": 2"), 19, "\"format_version\": 1");
  const auto parsed = parseEnvironmentState(text, "old.json");
  ASSERT_TRUE(parsed.ok()) << parsed.diagnostics().toString();
  state.contacts.clear();
  EXPECT_EQ(parsed.value(), state);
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
