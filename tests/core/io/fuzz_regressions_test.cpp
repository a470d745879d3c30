// Every input the fuzzers (fuzz/, docs/testing.md) found a crash, hang or sanitizer report
// with, fed to its reader in the normal build: each must now be refused with a message
// naming the file and the line (tests/data/fuzz-regressions/NAME/).

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <string>

#include "core/io/atomic_write.hpp"
#include "core/io/environment_state_file.hpp"
#include "core/io/generation_file.hpp"
#include "core/io/run_files.hpp"
#include "core/io/trajectory_file.hpp"

namespace gac::io {
namespace {

namespace fs = std::filesystem;

/// Feeds every regression input of fuzz target `name` to `parse`; returns how many there were.
int replay(const std::string& name, const std::function<Diagnostics(std::string_view, const std::string&)>& parse) {
  const fs::path folder = fs::path(GAC_SOURCE_DIR) / "tests/data/fuzz-regressions" / name;
  int inputs = 0;
  for (const auto& entry : fs::directory_iterator(folder)) {
    const auto text = readTextFile(entry.path());
    EXPECT_TRUE(text.ok()) << entry.path();
    if (!text) continue;
    ++inputs;
    const Diagnostics problems = parse(text.value(), entry.path().filename().string());
    EXPECT_TRUE(problems.hasErrors()) << entry.path();
    for (const Diagnostic& problem : problems.items())
      EXPECT_GT(problem.where.line, 0) << entry.path() << ": " << problem.toString();
  }
  return inputs;
}

template <typename Parse>
std::function<Diagnostics(std::string_view, const std::string&)> diagnosticsOf(Parse parse) {
  return [parse](std::string_view text, const std::string& file) { return parse(text, file).diagnostics(); };
}

// Numbers too large for a double (601E688) made nlohmann throw out_of_range, which the
// JSON readers did not catch: std::terminate.
// And a format_version beyond int (huge-format-version.json) was cast to int for the
// message: undefined behaviour, which UBSan stopped at.
TEST(FuzzRegressions, TrajectoryFiles) { EXPECT_EQ(replay("trajectory", diagnosticsOf(parseTrajectory)), 3); }

TEST(FuzzRegressions, AnUnsupportedFormatVersionIsQuotedAsWritten) {
  const std::string text = "{\n  \"format\": \"gac-trajectory\",\n  \"format_version\": 1e47\n}\n";
  const std::string errors = parseTrajectory(text, "t.json").diagnostics().toString();
  EXPECT_NE(errors.find("t.json:3: /format_version: version 1e+47 is not supported"), std::string::npos) << errors;
}

TEST(FuzzRegressions, EnvironmentStateFiles) {
  EXPECT_EQ(replay("environment_state", diagnosticsOf(parseEnvironmentState)), 2);
}

TEST(FuzzRegressions, GenomeAndSummaryFiles) {
  EXPECT_EQ(replay("run_files", diagnosticsOf(parseGenomeFile)), 2);
  EXPECT_EQ(replay("run_files", diagnosticsOf(parseRunSummary)), 2);
}

TEST(FuzzRegressions, GenerationFilesWithAnOverflowingNumber) {
  // Found in the other JSON readers; the generation file parsed the same way.
  const std::string text = "{\n  \"format\": \"gac-generation\",\n  \"generation\": 1e999\n}\n";
  const auto parsed = parseGenerationFile(text, "big.json");
  ASSERT_FALSE(parsed.ok());
  EXPECT_EQ(parsed.diagnostics().items().front().where.line, 3) << parsed.diagnostics().toString();
}

}  // namespace
}  // namespace gac::io
