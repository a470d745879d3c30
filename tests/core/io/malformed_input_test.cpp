// Damaged files never crash the readers: every truncation and many single-byte changes of
// real files give either a project or errors, never an exception or a hang.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "core/io/project_files.hpp"
#include "tests/core/io/rich_project.hpp"

namespace gac::io {
namespace {

namespace fs = std::filesystem;

/// Variants of `text`: every `step`-th prefix, and each `step`-th byte replaced by each of `bytes`.
std::vector<std::string> damagedVariants(const std::string& text, std::size_t step, const std::string& bytes) {
  std::vector<std::string> variants;
  for (std::size_t length = 0; length < text.size(); length += step) variants.push_back(text.substr(0, length));
  for (std::size_t at = 0; at < text.size(); at += step)
    for (char byte : bytes) {
      std::string changed = text;
      changed[at] = byte;
      variants.push_back(changed);
    }
  return variants;
}

/// Writes without fsync: these files are scratch, and hundreds of syncs are slow.
void writePlainly(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
}

TEST(MalformedInput, DamagedJsonGivesErrorsNotCrashes) {
  const std::string json = projectToJson(testing::richProject());
  std::size_t failures = 0;
  for (const std::string& variant : damagedVariants(json, 11, std::string("\"{}[]:0e\x01\xff", 10))) {
    auto parsed = parseProjectJson(variant, "damaged.gac.json");
    if (!parsed.ok()) {
      ++failures;
      ASSERT_TRUE(parsed.diagnostics().hasErrors());
      for (const Diagnostic& item : parsed.diagnostics().items())
        EXPECT_EQ(item.where.file, "damaged.gac.json");
    }
  }
  EXPECT_GT(failures, 1000u);
}

TEST(MalformedInput, NumberOverflowIsAnError) {
  auto parsed = parseProjectJson("{\"format_version\": 1, \"evolution\": {\"ga\": {\"mutation_range\": 1e999}}}", "big.gac.json");
  ASSERT_FALSE(parsed.ok());
  EXPECT_EQ(parsed.diagnostics().toString(), "big.gac.json:1: malformed JSON: number overflow parsing '1e999'\n");
}

TEST(MalformedInput, DamagedXmlGivesErrorsNotCrashes) {
  const fs::path folder = fs::temp_directory_path() / ("gac-damaged-xml-" + std::to_string(::getpid()));
  fs::create_directories(folder);
  const auto files = thesisXmlFiles(testing::richProject());
  std::size_t failures = 0;
  for (std::size_t damaged = 0; damaged < files.size(); ++damaged) {
    for (std::size_t i = 0; i < files.size(); ++i)
      writePlainly(folder / files[i].first, files[i].second);
    for (const std::string& variant : damagedVariants(files[damaged].second, 97, "<>\"/x9")) {
      writePlainly(folder / files[damaged].first, variant);
      auto loaded = loadThesisFolder(folder);
      if (!loaded.ok()) {
        ++failures;
        ASSERT_TRUE(loaded.diagnostics().hasErrors());
      }
    }
  }
  fs::remove_all(folder);
  EXPECT_GT(failures, 100u);
}

}  // namespace
}  // namespace gac::io
