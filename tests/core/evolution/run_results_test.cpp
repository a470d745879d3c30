#include "core/evolution/run_results.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

namespace gac::evolution {
namespace {

std::string readAll(const std::filesystem::path& path) {
  std::ifstream stream(path);
  std::ostringstream text;
  text << stream.rdbuf();
  return text.str();
}

TEST(RunResults, TrimmingTheLogDropsGenerationsAfterTheGenerationFileAndAHalfLine) {
  const auto log = std::filesystem::temp_directory_path() / "gac_trim_log_test.csv";
  {
    std::ofstream out(log);
    out << "generation,best,mean\n1,0.5,0.9\n2,0.4,0.8\n3,0.3,0.7\n4,0.2";  // killed while writing 4
  }
  EXPECT_FALSE(trimLogAfterGeneration(log, 2).hasErrors());
  EXPECT_EQ(readAll(log), "generation,best,mean\n1,0.5,0.9\n2,0.4,0.8\n");
  EXPECT_FALSE(trimLogAfterGeneration(log, 2).hasErrors());  // nothing more to trim
  EXPECT_EQ(readAll(log), "generation,best,mean\n1,0.5,0.9\n2,0.4,0.8\n");
  std::filesystem::remove(log);
  EXPECT_FALSE(trimLogAfterGeneration(log, 2).hasErrors());  // no log yet: fine
}

}  // namespace
}  // namespace gac::evolution
