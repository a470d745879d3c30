#pragma once
// The files of one `gac evolve` run (see docs/file-formats.md, "Run directory"):
// project.gac.json (as run), generation, log.csv, best.genome.json, summary.json and,
// with Save_environment_at_last_frame, the best individual's final physics state.

#include <filesystem>
#include <string>

namespace gac::evolution {

struct RunDirectory {
  std::filesystem::path root;

  std::filesystem::path project() const { return root / "project.gac.json"; }
  std::filesystem::path generationFile() const { return root / "generation"; }
  std::filesystem::path log() const { return root / "log.csv"; }
  std::filesystem::path bestGenome() const { return root / "best.genome.json"; }
  std::filesystem::path summary() const { return root / "summary.json"; }
  /// Where the best individual's final state goes (file name from the project settings).
  std::filesystem::path environmentState(const std::string& file_name) const {
    return root / std::filesystem::path(file_name).filename();
  }
};

}  // namespace gac::evolution
