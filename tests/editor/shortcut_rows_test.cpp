#include "editor/panels/shortcut_rows.hpp"

#include <gtest/gtest.h>

#include <string>

namespace gac::editor {
namespace {

TEST(ShortcutRows, TheHelpWindowListsEveryKey) {
  std::string all;
  for (const ShortcutRow& row : shortcutRows()) all += std::string(row.what) + ": " + row.keys + "\n";
  for (const char* key : {"F5", "1 / 2", "3 / 4", "5 stops", "F4", "F3", "Ctrl+M", "Ctrl+Q", "W move", "K adds"})
    EXPECT_NE(all.find(key), std::string::npos) << key << " is missing from:\n" << all;
}

}  // namespace
}  // namespace gac::editor
