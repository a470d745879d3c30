#include "core/io/run_files.hpp"

#include <cmath>
#include <filesystem>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace gac::io {
namespace {

using ::testing::HasSubstr;

TEST(RunFiles, SummaryRoundTripsBitForBit) {
  RunSummary summary;
  summary.seed = 18446744073709551557ull;
  summary.generations = 40;
  summary.evaluations = 4123;
  summary.best_fitness = 0.1 + 0.2;
  summary.best_genome = {0.1, 1.0 / 3.0, std::nextafter(0.5, 1.0)};
  summary.term_names = {"position:foot", "path_penalty", "blow_up"};
  summary.best_terms = {0.30000000000000004, 0.0, 0.0};
  summary.final_error_percent = 2.0 / 3.0;
  summary.wall_seconds = 12.5;
  summary.evaluations_per_second = 329.84;
  summary.threads = 2;
  summary.interrupted = true;
  auto parsed = parseRunSummary(formatRunSummary(summary), "summary.json");
  ASSERT_TRUE(parsed.ok()) << parsed.diagnostics().toString();
  EXPECT_EQ(parsed.value(), summary);
  EXPECT_THAT(formatRunSummary(summary), HasSubstr("\"position:foot\": 0.30000000000000004"));
}

TEST(RunFiles, SummaryWithoutFinalTargetsHasANullError) {
  RunSummary summary;
  const std::string text = formatRunSummary(summary);
  EXPECT_THAT(text, HasSubstr("\"final_error_percent\": null"));
  EXPECT_FALSE(parseRunSummary(text, "s.json").value().final_error_percent.has_value());
}

TEST(RunFiles, BadSummaryNamesFileLineAndMember) {
  auto broken = parseRunSummary("{\n  \"seed\": 1,\n  oops\n}", "run/summary.json");
  ASSERT_FALSE(broken.ok());
  EXPECT_THAT(broken.diagnostics().toString(), HasSubstr("run/summary.json:3"));
  auto missing = parseRunSummary("{\"seed\": \"x\"}", "summary.json");
  ASSERT_FALSE(missing.ok());
  EXPECT_THAT(missing.diagnostics().toString(), HasSubstr("/seed: must be a whole number"));
  EXPECT_THAT(missing.diagnostics().toString(), HasSubstr("/: missing member \"best_genome\""));
}

TEST(RunFiles, GenomeFileRoundTripsAndChecksGenes) {
  const std::vector<double> genome = {0.0, 0.123456789012345678, 1.0};
  EXPECT_EQ(formatGenomeFile(genome).substr(0, 11), "{\n  \"genome");
  auto parsed = parseGenomeFile(formatGenomeFile(genome), "best.genome.json");
  ASSERT_TRUE(parsed.ok());
  EXPECT_EQ(parsed.value(), genome);
  auto out_of_range = parseGenomeFile("{\"genome\": [0.5, 1.5]}", "g.json");
  ASSERT_FALSE(out_of_range.ok());
  EXPECT_THAT(out_of_range.diagnostics().toString(), HasSubstr("g.json:1: /genome/1: gene must be in [0, 1]"));
  EXPECT_FALSE(parseGenomeFile("[0.5]", "g.json").ok());
}

TEST(RunFiles, WritesAtomicallyAndReadsBack) {
  const auto directory = std::filesystem::temp_directory_path() / "gac_run_files_test";
  std::filesystem::remove_all(directory);
  std::filesystem::create_directories(directory);
  const std::vector<double> genome = {0.25, 0.75};
  ASSERT_FALSE(writeGenomeFile(directory / "best.genome.json", genome).hasErrors());
  EXPECT_EQ(readGenomeFile(directory / "best.genome.json").value(), genome);
  auto missing = readGenomeFile(directory / "nope.json");
  ASSERT_FALSE(missing.ok());
  EXPECT_THAT(missing.diagnostics().toString(), HasSubstr("nope.json"));
  std::filesystem::remove_all(directory);
}

TEST(RunFiles, EvaluationReportListsTermsInOrder) {
  EvaluationReport report{1.5, {"b", "a"}, {1.0, 0.5}, std::nullopt, false, true};
  const std::string text = formatEvaluationReport(report);
  EXPECT_LT(text.find("\"b\""), text.find("\"a\""));
  EXPECT_THAT(text, HasSubstr("\"fitness\": 1.5"));
  EXPECT_THAT(text, HasSubstr("\"matches_summary\": true"));
}

}  // namespace
}  // namespace gac::io
