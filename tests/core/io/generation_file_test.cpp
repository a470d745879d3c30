#include "core/io/generation_file.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "core/ga/analytic_problems.hpp"
#include "core/ga/genetic_algorithm.hpp"
#include "core/util/hashing.hpp"

namespace gac::io {
namespace {

namespace fs = std::filesystem;

fs::path freshDirectory(const std::string& name) {
  fs::path directory = fs::temp_directory_path() / ("gac_generation_file_" + name);
  fs::remove_all(directory);
  fs::create_directories(directory);
  return directory;
}

ga::GenerationSnapshot trickySnapshot() {
  ga::GenerationSnapshot snapshot;
  snapshot.dimension = 4;
  snapshot.population.generation = 12;
  snapshot.seed = 0xfedcba9876543210ULL;  // needs all 64 bits
  snapshot.settings_hash = 0x0123456789abcdefULL;
  snapshot.evaluations = 123456789012ULL;
  snapshot.seconds = 1.0 / 3.0;
  snapshot.locked_genes = {{1, 0.1}, {3, std::nextafter(1.0, 0.0)}};
  snapshot.term_names = {"distance", "penalty"};
  const double inf = std::numeric_limits<double>::infinity();
  snapshot.population.individuals = {
      {{0.1, 0.2, 1.0 / 3.0, std::nextafter(1.0, 0.0)}, {1e-300, {0.5, 2.0 / 3.0}}},
      {{0.0, 1.0, 5e-324, 0.7}, {123456.789, {inf, -inf}}},
      {{0.25, 0.5, 0.75, 1e-17}, {inf, {std::numeric_limits<double>::quiet_NaN(), 0.0}}},
  };
  return snapshot;
}

/// Bitwise equality (NaN == NaN), which operator== does not give.
void expectBitIdentical(const ga::GenerationSnapshot& a, const ga::GenerationSnapshot& b) {
  ASSERT_EQ(a.population.individuals.size(), b.population.individuals.size());
  for (std::size_t i = 0; i < a.population.individuals.size(); ++i) {
    const auto& x = a.population.individuals[i];
    const auto& y = b.population.individuals[i];
    ASSERT_EQ(x.genome.size(), y.genome.size());
    for (std::size_t g = 0; g < x.genome.size(); ++g)
      EXPECT_EQ(std::bit_cast<std::uint64_t>(x.genome[g]), std::bit_cast<std::uint64_t>(y.genome[g]));
    EXPECT_EQ(std::bit_cast<std::uint64_t>(x.result.fitness), std::bit_cast<std::uint64_t>(y.result.fitness));
    ASSERT_EQ(x.result.terms.size(), y.result.terms.size());
    for (std::size_t t = 0; t < x.result.terms.size(); ++t)
      EXPECT_EQ(std::isnan(x.result.terms[t]) ? 0 : std::bit_cast<std::uint64_t>(x.result.terms[t]),
                std::isnan(y.result.terms[t]) ? 0 : std::bit_cast<std::uint64_t>(y.result.terms[t]));
  }
  EXPECT_EQ(a.population.generation, b.population.generation);
  EXPECT_EQ(a.dimension, b.dimension);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.settings_hash, b.settings_hash);
  EXPECT_EQ(a.evaluations, b.evaluations);
  EXPECT_EQ(a.seconds, b.seconds);
  EXPECT_EQ(a.locked_genes, b.locked_genes);
  EXPECT_EQ(a.term_names, b.term_names);
}

TEST(GenerationFile, RoundTripsEveryDoubleExactly) {
  const fs::path file = freshDirectory("round_trip") / "generation.json";
  const ga::GenerationSnapshot snapshot = trickySnapshot();
  ASSERT_FALSE(writeGenerationFile(file, snapshot).hasErrors());
  const auto read = readGenerationFile(file);
  ASSERT_TRUE(read.ok()) << read.diagnostics().toString();
  expectBitIdentical(read.value(), snapshot);
  // Writing what was read gives the same text.
  EXPECT_EQ(formatGenerationFile(read.value()), formatGenerationFile(snapshot));
}

TEST(GenerationFile, RoundTripsRandomGenomesBitForBit) {
  ga::AnalyticProblem sphere(ga::sphereFunction, 30);
  GaSettings settings;
  settings.number_of_individuals = 40;
  ga::GeneticAlgorithm algorithm(sphere, settings, 1);
  algorithm.initialise();
  algorithm.step();
  const auto parsed = parseGenerationFile(formatGenerationFile(algorithm.snapshot()), "x");
  ASSERT_TRUE(parsed.ok()) << parsed.diagnostics().toString();
  EXPECT_EQ(parsed.value(), algorithm.snapshot());
}

TEST(GenerationFile, ObserverWritesAfterEveryGenerationAndResumingEqualsAnUnbrokenRun) {
  const fs::path file = freshDirectory("resume") / "Last_generation_file.json";
  ga::AnalyticProblem rastrigin(ga::rastriginFunction, 10);
  GaSettings settings;
  settings.number_of_individuals = 40;
  settings.number_of_generations = 30;
  settings.good_solution_value = -1;
  settings.seed = 77;

  ga::GeneticAlgorithm unbroken(rastrigin, settings, 2);
  unbroken.run();

  ga::GeneticAlgorithm interrupted(rastrigin, settings, 1);
  GenerationFileObserver writer(file, interrupted);
  interrupted.addObserver(writer);
  interrupted.initialise();
  for (int g = 0; g < 11; ++g) interrupted.step();
  EXPECT_FALSE(writer.diagnostics().hasErrors());
  // Nothing but the file carries the run over.
  const auto saved = readGenerationFile(file);
  ASSERT_TRUE(saved.ok()) << saved.diagnostics().toString();
  EXPECT_EQ(saved.value().population.generation, 12);

  ga::GeneticAlgorithm resumed(rastrigin, settings, 8);
  EXPECT_TRUE(resumed.loadGeneration(saved.value()).items().empty());
  resumed.run();
  EXPECT_EQ(resumed.population(), unbroken.population());
  EXPECT_EQ(ga::populationHash(resumed.population()), ga::populationHash(unbroken.population()));
  EXPECT_EQ(resumed.stats().evaluations, unbroken.stats().evaluations);
}

TEST(GenerationFile, WritingLeavesNoTemporaryAndReplacesTheOldFile) {
  const fs::path directory = freshDirectory("atomic");
  const fs::path file = directory / "g.json";
  ga::GenerationSnapshot snapshot = trickySnapshot();
  ASSERT_FALSE(writeGenerationFile(file, snapshot).hasErrors());
  snapshot.population.generation = 13;
  ASSERT_FALSE(writeGenerationFile(file, snapshot).hasErrors());
  EXPECT_EQ(readGenerationFile(file).value().population.generation, 13);
  EXPECT_EQ(std::distance(fs::directory_iterator(directory), fs::directory_iterator{}), 1);
}

TEST(GenerationFile, UnwritablePlaceIsAnErrorNamingTheFile) {
  const Diagnostics written = writeGenerationFile("/nonexistent-dir/g.json", trickySnapshot());
  ASSERT_TRUE(written.hasErrors());
  EXPECT_NE(written.toString().find("/nonexistent-dir/g.json"), std::string::npos);
}

std::string errorsOf(std::string_view text) {
  const auto parsed = parseGenerationFile(text, "gen.json");
  EXPECT_FALSE(parsed.ok());
  return parsed.diagnostics().toString();
}

TEST(GenerationFile, BadJsonNamesTheLine) {
  const std::string text = "{\n  \"format\": \"gac-generation\",\n  \"generation\": oops\n}\n";
  const std::string errors = errorsOf(text);
  EXPECT_NE(errors.find("gen.json:3:"), std::string::npos) << errors;
  EXPECT_NE(errors.find("not valid JSON"), std::string::npos) << errors;
}

TEST(GenerationFile, EveryStructuralProblemIsReportedWithItsElement) {
  std::string text = formatGenerationFile(trickySnapshot());
  auto replace = [&](const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  };
  replace("\"format_version\": 1", "\"format_version\": 9");
  replace("\"seed\": 18364758544493064720", "\"seed\": -5");
  replace("\"genome\":[0.1,0.2", "\"genome\":[1.5,0.2");
  replace("\"fitness\":123456.789", "\"fitness\":\"big\"");
  const std::string errors = errorsOf(text);
  EXPECT_NE(errors.find("gen.json:3: /format_version: version 9 is not supported"), std::string::npos) << errors;
  EXPECT_NE(errors.find("gen.json:6: /seed: must not be negative"), std::string::npos) << errors;
  EXPECT_NE(errors.find("gen.json:13: /individuals/0/genome/0: a gene must be in [0,1]"), std::string::npos) << errors;
  EXPECT_NE(errors.find("gen.json:14: /individuals/1/fitness: must be a number, \"inf\", \"-inf\" or \"nan\""), std::string::npos) << errors;
}

TEST(GenerationFile, MissingFieldsAndWrongDimension) {
  const std::string errors = errorsOf(
      R"({"format": "gac-generation", "format_version": 1, "generation": 2, "dimension": 3,
          "seed": 1, "evaluations": 5, "seconds": 0, "individuals": [{"fitness": 1, "genome": [0.5]}]})");
  EXPECT_NE(errors.find("/: missing member \"settings_hash\""), std::string::npos) << errors;
  EXPECT_NE(errors.find("/individuals/0/genome: has 1 genes, \"dimension\" says 3"), std::string::npos) << errors;
  EXPECT_NE(errorsOf(R"({"format": "gac-project"})").find("not a generation file"), std::string::npos);
  EXPECT_NE(errorsOf("[1, 2]").find("must be a JSON object"), std::string::npos);
}

TEST(GenerationFile, LoadingIntoAnAlgorithmNamesTheFileInEveryProblem) {
  const fs::path file = freshDirectory("load") / "three.json";
  ga::AnalyticProblem three(ga::sphereFunction, 3);
  GaSettings settings;
  settings.number_of_individuals = 10;
  ga::GeneticAlgorithm source(three, settings, 1);
  source.initialise();
  ASSERT_FALSE(writeGenerationFile(file, source.snapshot()).hasErrors());

  ga::GeneticAlgorithm same(three, settings, 1);
  EXPECT_TRUE(loadGenerationFile(same, file).items().empty());
  EXPECT_EQ(same.population(), source.population());

  ga::AnalyticProblem four(ga::sphereFunction, 4);
  ga::GeneticAlgorithm other(four, settings, 1);
  const Diagnostics loaded = loadGenerationFile(other, file);
  ASSERT_TRUE(loaded.hasErrors());
  EXPECT_NE(loaded.toString().find(file.string() + ":0: the generation has genomes of 3 genes"),
            std::string::npos) << loaded.toString();
  EXPECT_TRUE(loadGenerationFile(other, "/nonexistent-dir/x.json").hasErrors());
}

TEST(GenerationFile, MissingFileIsAnError) {
  const auto read = readGenerationFile("/nonexistent-dir/none.json");
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.diagnostics().toString().find("/nonexistent-dir/none.json:0: cannot open the file"),
            std::string::npos) << read.diagnostics().toString();
}

}  // namespace
}  // namespace gac::io
