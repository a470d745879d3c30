#pragma once
// A fresh, empty folder for one test under the system temp directory, removed afterwards.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <unistd.h>

#include "core/io/atomic_write.hpp"

namespace gac::test {

class TempFolder {
 public:
  /// Named for `name` (by default the running test's) and the process.
  explicit TempFolder(const std::string& name = ::testing::UnitTest::GetInstance()->current_test_info()->name())
      : path_(std::filesystem::temp_directory_path() / ("gac-test-" + name + "-" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempFolder() { std::filesystem::remove_all(path_); }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;

  const std::filesystem::path& path() const { return path_; }
  /// Writes `text` to `name` inside the folder and returns its path.
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    EXPECT_FALSE(io::writeFileAtomically(path_ / name, text).hasErrors());
    return path_ / name;
  }

 private:
  std::filesystem::path path_;
};

}  // namespace gac::test
