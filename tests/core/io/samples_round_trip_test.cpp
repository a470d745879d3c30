// Every sample project: valid, and JSON -> XML -> JSON -> XML gives identical XML bytes.

#include <gtest/gtest.h>

#include <filesystem>

#include <unistd.h>

#include "core/io/project_files.hpp"

namespace gac::io {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> sampleProjectFiles() {
  std::vector<fs::path> files;
  const fs::path samples = fs::path(GAC_SOURCE_DIR) / "samples";
  if (!fs::is_directory(samples)) return files;
  for (const auto& folder : fs::directory_iterator(samples))
    if (folder.is_directory())
      for (const auto& entry : fs::directory_iterator(folder.path()))
        if (isProjectJsonPath(entry.path())) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

TEST(SampleProjects, EachIsValidAndRoundTripsThroughXmlByteForByte) {
  const auto files = sampleProjectFiles();
  ASSERT_FALSE(files.empty()) << "no samples/*/*.gac.json";
  const fs::path work = fs::temp_directory_path() / ("gac-samples-test-" + std::to_string(::getpid()));
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    auto from_json = loadProject(file);
    ASSERT_TRUE(from_json.ok()) << from_json.diagnostics().toString();
    EXPECT_FALSE(from_json.diagnostics().hasErrors());
    const auto first_xml = thesisXmlFiles(from_json.value());
    const fs::path folder = work / file.parent_path().filename();
    ASSERT_FALSE(saveThesisFolder(from_json.value(), folder).hasErrors());
    auto from_xml = loadThesisFolder(folder);
    ASSERT_TRUE(from_xml.ok()) << from_xml.diagnostics().toString();
    EXPECT_TRUE(from_xml.value() == from_json.value());
    const std::string json_again = projectToJson(from_xml.value());
    EXPECT_EQ(json_again, projectToJson(from_json.value()));
    auto reparsed = parseProjectJson(json_again, "again.gac.json");
    ASSERT_TRUE(reparsed.ok());
    EXPECT_EQ(thesisXmlFiles(reparsed.value()), first_xml);
  }
  fs::remove_all(work);
}

}  // namespace
}  // namespace gac::io
