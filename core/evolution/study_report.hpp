#pragma once
// `gac study`'s result files: results.json / results.md (one row per project) and, for the
// operator study, operators.json / operators.md (one row per combination). See docs/study.md.

#include <filesystem>
#include <string>
#include <vector>

#include "core/evolution/operator_combinations.hpp"
#include "core/evolution/study_run.hpp"
#include "core/util/diagnostics.hpp"

namespace gac::evolution {

/// Where and how the study ran, for the files' header.
struct StudyHeader {
  std::string date;          // local time, "YYYY-mm-dd HH:MM:SS ZONE"
  std::string host;
  unsigned cores = 0;        // std::thread::hardware_concurrency()
  std::string command_line;  // exactly as typed (shell-quoted where needed)
};

/// Every run of one project.
struct ProjectStudy {
  std::string name;          // DIR/<name>/ holds its runs
  std::string path;          // as given on the command line
  RunBudget budget;
  int threads = 0;
  std::vector<StudyRun> runs;  // seed order
};

/// Every run of one operator combination.
struct CombinationStudy {
  OperatorCombination combination;
  std::vector<StudyRun> runs;  // seed order
};

/// The operator study of one project.
struct OperatorStudy {
  std::string name;
  std::string path;
  RunBudget budget;
  int threads = 0;
  std::vector<CombinationStudy> combinations;
};

/// "60 s", "200 evaluations", "60 s or 200 evaluations", "none".
std::string describeBudget(const RunBudget& budget);

std::string formatStudyJson(const StudyHeader& header, const std::vector<ProjectStudy>& projects);
std::string formatStudyMarkdown(const StudyHeader& header, const std::vector<ProjectStudy>& projects);
/// Writes `directory`/results.json and results.md, each atomically.
Diagnostics writeStudyResults(const std::filesystem::path& directory, const StudyHeader& header,
                              const std::vector<ProjectStudy>& projects);

std::string formatOperatorStudyJson(const StudyHeader& header, const OperatorStudy& study);
std::string formatOperatorStudyMarkdown(const StudyHeader& header, const OperatorStudy& study);
/// Writes `directory`/operators.json and operators.md, each atomically.
Diagnostics writeOperatorStudy(const std::filesystem::path& directory, const StudyHeader& header,
                               const OperatorStudy& study);

}  // namespace gac::evolution
