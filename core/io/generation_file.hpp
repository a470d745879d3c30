#pragma once
// The generation file (thesis Last_generation_file.dna): the whole population with its
// fitness, the generation number and everything needed to continue the run bit for bit
// (for CMA-ES also its search state, format_version 2). JSON; see docs/file-formats.md,
// "Generation file".

#include <filesystem>
#include <string>
#include <string_view>

#include "core/ga/generation_observer.hpp"
#include "core/ga/generation_snapshot.hpp"
#include "core/util/diagnostics.hpp"

namespace gac::ga {
class Optimiser;
}

namespace gac::io {

/// The newest format_version this code reads; it writes 1 for a GA run (as ever) and 2 for
/// a CMA-ES run (the "optimiser" and "cmaes" members).
inline constexpr int kGenerationFileVersion = 2;

/// The file's text for snapshot; doubles written so they read back bit-identical.
std::string formatGenerationFile(const ga::GenerationSnapshot& snapshot);
/// Parses a generation file's text; `file` names it in diagnostics.
Result<ga::GenerationSnapshot> parseGenerationFile(std::string_view text, const std::string& file);

/// Writes snapshot to path atomically.
Diagnostics writeGenerationFile(const std::filesystem::path& path,
                                const ga::GenerationSnapshot& snapshot);
/// Reads a generation file; every problem names the file, line (when known) and element.
Result<ga::GenerationSnapshot> readGenerationFile(const std::filesystem::path& path);

/// Reads a generation file and continues algorithm from it (thesis load_generation);
/// every problem, including the algorithm's (wrong dimension, other settings), names path.
Diagnostics loadGenerationFile(ga::Optimiser& algorithm, const std::filesystem::path& path);

/// Rewrites the generation file after every generation of an algorithm.
class GenerationFileObserver : public ga::GenerationObserver {
 public:
  /// Writes algorithm.snapshot() to path (the algorithm must outlive the observer).
  GenerationFileObserver(std::filesystem::path path, const ga::Optimiser& algorithm)
      : path_(std::move(path)), algorithm_(algorithm) {}
  void onGeneration(const ga::GenerationStats& stats, const ga::Population& population) override;
  /// Problems writing so far (the run goes on; the previous file stays intact).
  const Diagnostics& diagnostics() const { return diagnostics_; }

 private:
  std::filesystem::path path_;
  const ga::Optimiser& algorithm_;
  Diagnostics diagnostics_;
};

}  // namespace gac::io
