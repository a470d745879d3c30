// The files the editor keeps in the user's config directory.

#include "editor/files/config_files.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/io/atomic_write.hpp"
#include "tests/temp_folder.hpp"

namespace gac::editor {
namespace {

namespace fs = std::filesystem;
using test::TempFolder;

TEST(ConfigFiles, AreInTheConfigFolderAndNowhereWithoutOne) {
  EditorState state;
  EXPECT_EQ(configFile(state, "recent-files.txt"), "");
  state.user_paths.config_dir = "/home/u/.config/gac";
  EXPECT_EQ(configFile(state, "recent-files.txt"), "/home/u/.config/gac/recent-files.txt");
}

TEST(ConfigFiles, StoringMakesTheConfigFolder) {
  TempFolder folder;
  EditorState state;
  state.user_paths.config_dir = (folder.path() / "new" / "config").string();
  const std::string file = configFile(state, "export-folder.txt");
  storeConfigFile(state, file, "/exports\n", "the export folder");
  auto text = io::readTextFile(file);
  ASSERT_TRUE(text) << text.diagnostics().toString();
  EXPECT_EQ(text.value(), "/exports\n");
  EXPECT_EQ(state.status_message, "");
}

TEST(ConfigFiles, AFileThatCannotBeStoredIsSaidInTheStatusBar) {
  TempFolder folder;
  EditorState state;
  // A plain file where the config folder should be: neither the folder nor the file can be made.
  state.user_paths.config_dir = folder.write("config", "not a folder").string();
  const std::string file = configFile(state, "run-folders.txt");
  storeConfigFile(state, file, "a\tb\n", "the runs folder");
  EXPECT_EQ(state.status_message, "Cannot store the runs folder in " + file);
  EXPECT_FALSE(fs::exists(file));
}

}  // namespace
}  // namespace gac::editor
