#include "core/evolution/run_results.hpp"

#include <cstdlib>
#include <sstream>

#include "core/io/atomic_write.hpp"
#include "core/io/environment_state_file.hpp"
#include "core/io/project_files.hpp"
#include "core/util/same_bits.hpp"

namespace gac::evolution {

namespace {

std::string describe(double value) {
  std::ostringstream text;
  text.precision(17);
  text << value;
  return text.str();
}

}  // namespace

Result<io::RunSummary> writeRunResults(BestEvaluation& best_evaluation, const Project& project,
                                       const EvolutionSnapshot& snapshot, const RunDirectory& directory, int threads,
                                       bool interrupted) {
  Diagnostics diagnostics;
  fitness::EvaluationRequest request;
  request.capture_final_state = project.evolution.save_environment_at_last_frame;
  const std::shared_ptr<const fitness::AnimationEvaluation> evaluation =
      best_evaluation.of(snapshot.best_genome, request);
  const fitness::AnimationEvaluation& best = *evaluation;

  io::RunSummary summary;
  summary.seed = snapshot.settings.seed;
  summary.generations = snapshot.stats.generation;
  summary.evaluations = snapshot.stats.evaluations;
  summary.best_fitness = snapshot.best_result.fitness;
  summary.best_genome = snapshot.best_genome;
  summary.term_names = snapshot.term_names;
  summary.best_terms = snapshot.best_result.terms;
  summary.final_error_percent = best.valuation.final_error_percent;
  summary.blew_up = best.valuation.blew_up;
  summary.wall_seconds = snapshot.stats.seconds;
  summary.evaluations_per_second =
      snapshot.stats.seconds > 0 ? static_cast<double>(snapshot.stats.evaluations) / snapshot.stats.seconds : 0.0;
  summary.threads = threads;
  summary.interrupted = interrupted;
  if (!sameBits(best.valuation.fitness, summary.best_fitness))
    diagnostics.warning({directory.summary().string(), 0, "best_fitness"},
                        "re-evaluating the best genome gave " + describe(best.valuation.fitness) + ", not " +
                            describe(summary.best_fitness) + " (the simulation is not deterministic)");

  diagnostics.append(io::writeGenomeFile(directory.bestGenome(), summary.best_genome));
  if (best.final_state)
    diagnostics.append(io::saveEnvironmentState(
        directory.environmentState(project.evolution.save_environment_file), *best.final_state));
  diagnostics.append(io::writeRunSummary(directory.summary(), summary));
  if (diagnostics.hasErrors()) return Result<io::RunSummary>::failure(diagnostics);
  return Result<io::RunSummary>(std::move(summary), diagnostics);
}

Result<Replay> replayRun(const RunDirectory& directory) {
  Diagnostics diagnostics;
  auto project = io::loadProject(directory.project());
  auto genome = io::readGenomeFile(directory.bestGenome());
  auto summary = io::readRunSummary(directory.summary());
  diagnostics.append(project.diagnostics());
  diagnostics.append(genome.diagnostics());
  diagnostics.append(summary.diagnostics());
  if (!project || !genome || !summary) return Result<Replay>::failure(diagnostics);

  std::optional<fitness::StartState> start;
  if (project->evolution.load_environment) {
    auto state = io::loadEnvironmentState(project->evolution.load_environment_file);
    diagnostics.append(state.diagnostics());
    if (!state) return Result<Replay>::failure(diagnostics);
    start = fitness::StartState{state.value(), project->evolution.load_environment_file};
  }
  auto problem = fitness::AnimationProblem::create(project.value(), std::move(start));
  diagnostics.append(problem.diagnostics());
  if (!problem) return Result<Replay>::failure(diagnostics);
  if (genome->size() != problem.value()->dimension()) {
    diagnostics.error({directory.bestGenome().string(), 0, "/genome"},
                      "has " + std::to_string(genome->size()) + " genes; the project needs " +
                          std::to_string(problem.value()->dimension()));
    return Result<Replay>::failure(diagnostics);
  }

  auto state = problem.value()->makeState();
  const fitness::AnimationEvaluation evaluation = problem.value()->evaluate(genome.value(), *state);
  Replay replay;
  replay.report.fitness = evaluation.valuation.fitness;
  replay.report.term_names = problem.value()->termNames();
  replay.report.terms = evaluation.valuation.terms;
  replay.report.final_error_percent = evaluation.valuation.final_error_percent;
  replay.report.blew_up = evaluation.valuation.blew_up;
  replay.summary = summary.value();
  replay.matches_summary = true;
  auto mismatch = [&](const std::string& what) {
    if (replay.matches_summary) replay.mismatch = what;
    replay.matches_summary = false;
  };
  if (!sameBits(replay.report.fitness, replay.summary.best_fitness))
    mismatch("fitness " + describe(replay.report.fitness) + " != summary " + describe(replay.summary.best_fitness));
  if (replay.report.term_names != replay.summary.term_names) mismatch("the term names differ from summary.json");
  for (std::size_t i = 0; i < replay.report.terms.size() && i < replay.summary.best_terms.size(); ++i)
    if (!sameBits(replay.report.terms[i], replay.summary.best_terms[i]))
      mismatch("term " + replay.report.term_names[i] + " " + describe(replay.report.terms[i]) + " != summary " +
               describe(replay.summary.best_terms[i]));
  if (replay.summary.best_genome != genome.value()) mismatch("best.genome.json differs from summary.json's best_genome");
  return Result<Replay>(std::move(replay), diagnostics);
}

Diagnostics trimLogAfterGeneration(const std::filesystem::path& log, int generation) {
  auto text = io::readTextFile(log);
  if (!text) return {};  // no log yet: nothing to trim
  std::istringstream lines(text.value());
  std::string line;
  std::string kept;
  bool header = true;
  bool trimmed = false;
  while (std::getline(lines, line)) {
    if (!header) {
      // A line starts with its generation number.
      const int line_generation = std::atoi(line.c_str());
      if (line_generation > generation || line.empty()) {
        trimmed = true;
        continue;
      }
    }
    header = false;
    kept += line + "\n";
  }
  if (!trimmed) return {};
  return io::writeFileAtomically(log, kept);
}

}  // namespace gac::evolution
