#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "core/io/atomic_write.hpp"
#include "core/io/project_files.hpp"
#include "tests/core/io/rich_project.hpp"
#include "tests/temp_folder.hpp"

namespace gac::io {
namespace {

namespace fs = std::filesystem;

using test::TempFolder;

std::string readAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(AtomicWrite, WritesAndReplacesWithoutLeavingTemporaries) {
  TempFolder folder("atomic");
  const fs::path file = folder.path() / "out.txt";
  ASSERT_FALSE(writeFileAtomically(file, "first").hasErrors());
  ASSERT_FALSE(writeFileAtomically(file, "second").hasErrors());
  EXPECT_EQ(readAll(file), "second");
  EXPECT_EQ(std::distance(fs::directory_iterator(folder.path()), fs::directory_iterator()), 1);
}

TEST(AtomicWrite, ReportsAFolderThatDoesNotExist) {
  TempFolder folder("atomic-missing");
  const fs::path file = folder.path() / "no" / "such" / "out.txt";
  const Diagnostics problems = writeFileAtomically(file, "x");
  ASSERT_TRUE(problems.hasErrors());
  EXPECT_EQ(problems.items()[0].toString(),
            file.string() + ":0: cannot create a temporary file beside it: No such file or directory");
}

TEST(LoadProject, LoadsAFileAndAFolderHoldingOne) {
  TempFolder folder("load");
  const fs::path file = folder.path() / "rich.gac.json";
  ASSERT_FALSE(saveProjectJson(testing::richProject(), file).hasErrors());
  auto from_file = loadProject(file);
  ASSERT_TRUE(from_file.ok()) << from_file.diagnostics().toString();
  EXPECT_TRUE(from_file.value() == testing::richProject());
  auto from_folder = loadProject(folder.path());
  ASSERT_TRUE(from_folder.ok()) << from_folder.diagnostics().toString();
  EXPECT_TRUE(from_folder.value() == testing::richProject());
  EXPECT_EQ(from_folder->structure.bodies[0].source.file, file.string());
  EXPECT_EQ(from_folder->structure.bodies[0].source.element, "/structure/bodies/0");
}

TEST(LoadProject, RefusesAmbiguousAndMissingPaths) {
  TempFolder folder("ambiguous");
  ASSERT_FALSE(saveProjectJson(testing::richProject(), folder.path() / "a.gac.json").hasErrors());
  ASSERT_FALSE(saveProjectJson(testing::richProject(), folder.path() / "b.gac.json").hasErrors());
  auto two = loadProject(folder.path());
  ASSERT_FALSE(two.ok());
  EXPECT_EQ(two.diagnostics().toString(), folder.path().string() +
                                              ":0: the folder holds 2 .gac.json files (a.gac.json, b.gac.json); "
                                              "name the one to use\n");
  auto missing = loadProject(folder.path() / "nothing.gac.json");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.diagnostics().toString(), (folder.path() / "nothing.gac.json").string() + ":0: no such file or folder\n");
  ASSERT_FALSE(writeFileAtomically(folder.path() / "notes.txt", "hello").hasErrors());
  auto other = loadProject(folder.path() / "notes.txt");
  ASSERT_FALSE(other.ok());
  EXPECT_NE(other.diagnostics().toString().find("not a project"), std::string::npos);
}

}  // namespace
}  // namespace gac::io
