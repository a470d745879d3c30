// `gac replay RUN_DIR [--json]`: evaluates a run's best genome again from its files and
// prints its terms; exit code 1 unless it equals summary.json bit for bit.

#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "app/cli/command.hpp"
#include "core/evolution/run_directory.hpp"
#include "core/evolution/run_results.hpp"

namespace gac::cli {

namespace {

struct ReplayOptions {
  std::string run_dir;
  bool json = false;
};

int runReplay(const ReplayOptions& options) {
  auto replay = evolution::replayRun(evolution::RunDirectory{options.run_dir});
  if (!replay.diagnostics().items().empty()) {
    std::cerr << replay.diagnostics().toString();
    if (replay.diagnostics().toString().back() != '\n') std::cerr << '\n';
  }
  if (!replay) return 1;
  const evolution::Replay& result = replay.value();
  if (options.json) {
    io::EvaluationReport report = result.report;
    report.matches_summary = result.matches_summary;
    std::cout << io::formatEvaluationReport(report);
  } else {
    std::printf("fitness %.17g\n", result.report.fitness);
    for (std::size_t i = 0; i < result.report.terms.size(); ++i)
      std::printf("  %-32s %.17g\n", result.report.term_names[i].c_str(), result.report.terms[i]);
    if (result.report.final_error_percent) std::printf("final error %.6g%%\n", *result.report.final_error_percent);
    if (result.report.blew_up) std::printf("the physics blew up\n");
    std::printf("%s\n", result.matches_summary ? "matches summary.json bit for bit" : "DIFFERS from summary.json");
  }
  if (!result.matches_summary) {
    std::cerr << options.run_dir << "/summary.json: replay differs: " << result.mismatch << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

void registerReplayCommand(CLI::App& app, CommandContext& context) {
  auto options = std::make_shared<ReplayOptions>();
  CLI::App* command = app.add_subcommand("replay", "Re-evaluate a run's best genome and compare with its summary");
  command->add_option("RUN_DIR", options->run_dir, "Run directory written by `gac evolve`")->required();
  command->add_flag("--json", options->json, "Print one JSON object");
  command->callback([options, &context] { context.exit_code = runReplay(*options); });
}

}  // namespace gac::cli
