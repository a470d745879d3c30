// `gac study PROJECT... --seeds N --budget-seconds S`: the results table. Runs `gac evolve`'s
// evolution for every project and seed on a budget, measures each run's best genome (final
// error, upright) and writes DIR/results.json and DIR/results.md; `--operators` compares every
// selection x crossover x mutation combination on one project instead; `--optimisers ga,cmaes`
// runs every project under each optimiser, a row each. See docs/study.md.

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "app/cli/command.hpp"
#include "core/evolution/operator_combinations.hpp"
#include "core/evolution/run_session.hpp"
#include "core/evolution/study_report.hpp"
#include "core/evolution/study_run.hpp"
#include "core/io/project_files.hpp"
#include "core/model/enum_names.hpp"
#include "core/util/number_format.hpp"

namespace gac::cli {

namespace {

namespace fs = std::filesystem;

struct StudyOptions {
  std::vector<std::string> projects;  // PATH or PATH=SECONDS
  int seeds = 0;
  std::optional<double> budget_seconds;
  std::optional<int> threads;
  std::string out;
  long long first_seed = 1;
  std::optional<long long> max_evaluations;
  bool operators = false;
  std::vector<std::string> optimisers;  // empty: each project's own
  bool quiet = false;
  std::vector<std::string> arguments;  // the command line
};

/// A project to study, loaded and checked.
struct StudyProject {
  std::string name;  // DIR/<name>/, with -OPTIMISER under --optimisers
  std::string path;  // as given
  Project project;
  evolution::RunBudget budget;
  int threads = 0;
};

void printText(const std::string& text) {
  if (text.empty()) return;
  std::cerr << text;
  if (text.back() != '\n') std::cerr << '\n';
}

// Fails the study with a message on stderr.
int refuse(const std::string& message) {
  std::cerr << "gac study: " << message << "\n";
  return 1;
}

// An argument as a shell would need it to give the same word back.
std::string shellQuoted(const std::string& word) {
  const bool plain = !word.empty() && word.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                                             "0123456789-_./=:,+@%") == std::string::npos;
  if (plain) return word;
  std::string quoted = "'";
  for (char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

evolution::StudyHeader makeHeader(const std::vector<std::string>& arguments) {
  evolution::StudyHeader header;
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char date[64];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M:%S %Z", &local);
  header.date = date;
  char host[256] = {};
  if (gethostname(host, sizeof host - 1) == 0) header.host = host;
  header.cores = std::thread::hardware_concurrency();
  for (std::size_t i = 0; i < arguments.size(); ++i) header.command_line += (i ? " " : "") + shellQuoted(arguments[i]);
  return header;
}

std::string defaultOutDirectory() {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char name[64];
  std::strftime(name, sizeof name, "study-%Y%m%d-%H%M%S", &local);
  return name;
}

// The name of a project's folder in DIR: the folder's name, or the file's without .gac.json.
std::string projectName(const fs::path& path) {
  const fs::path clean = path.lexically_normal();
  fs::path last = clean.filename().empty() ? clean.parent_path().filename() : clean.filename();
  std::string name = last.string();
  const std::string suffix(io::kProjectFileSuffix);
  if (name.size() > suffix.size() && name.ends_with(suffix)) name.resize(name.size() - suffix.size());
  return name;
}

// PATH, or PATH=SECONDS (a budget for this project) when PATH itself does not exist.
struct ProjectArgument {
  std::string path;
  std::optional<double> seconds;
  std::string seconds_text;
};

ProjectArgument splitProjectArgument(const std::string& argument) {
  const auto equals = argument.rfind('=');
  if (equals == std::string::npos || fs::exists(argument)) return {argument, std::nullopt, ""};
  const std::string seconds_text = argument.substr(equals + 1);
  return {argument.substr(0, equals), parseNumber(seconds_text), seconds_text};
}

bool validSeconds(double seconds) { return std::isfinite(seconds) && seconds >= 0; }

// One copy of `project` per optimiser of --optimisers, each named for its optimiser; without
// it, the project as it is.
std::vector<StudyProject> perOptimiser(const StudyProject& project, const std::vector<std::string>& optimisers) {
  if (optimisers.empty()) return {project};
  std::vector<StudyProject> copies;
  for (const std::string& name : optimisers) {
    StudyProject copy = project;
    copy.name += "-" + name;
    copy.project.evolution.ga.optimiser = *parseOptimiserKind(name);
    copies.push_back(std::move(copy));
  }
  return copies;
}

// Loads and checks every project; nullopt (after saying why) on the first problem.
std::optional<std::vector<StudyProject>> loadProjects(const StudyOptions& options) {
  std::vector<StudyProject> projects;
  std::set<std::string> names;
  for (const std::string& argument : options.projects) {
    const ProjectArgument split = splitProjectArgument(argument);
    if (!split.seconds_text.empty() || split.path != argument) {
      if (!split.seconds || !validSeconds(*split.seconds)) {
        refuse("project budget in \"" + argument + "\" must be 0 (unlimited) or more seconds, got \"" +
               split.seconds_text + "\"");
        return std::nullopt;
      }
    }
    if (!fs::exists(split.path)) {
      refuse("project " + split.path + " does not exist");
      return std::nullopt;
    }
    auto loaded = io::loadProject(split.path);
    printText(loaded.diagnostics().toString());
    if (!loaded) {
      refuse("cannot load project " + split.path);
      return std::nullopt;
    }
    StudyProject study;
    study.path = split.path;
    study.name = projectName(split.path);
    study.project = std::move(loaded).value();
    evolution::makeEnvironmentFileAbsolute(study.project, io::projectFolder(split.path));
    if (options.threads) study.project.evolution.ga.threads = *options.threads;
    study.threads = evolution::resolvedThreadCount(study.project.evolution.ga.threads);
    const std::optional<double> seconds = split.seconds ? split.seconds : options.budget_seconds;
    if (seconds && *seconds > 0) study.budget.seconds = *seconds;
    if (options.max_evaluations) study.budget.evaluations = static_cast<std::uint64_t>(*options.max_evaluations);
    if (!study.budget.seconds && !study.budget.evaluations) {
      refuse("project " + split.path +
             " has no budget: give --budget-seconds above 0 (or PROJECT=SECONDS), or --max-evaluations "
             "(--budget-seconds 0 means unlimited only with --max-evaluations)");
      return std::nullopt;
    }
    for (StudyProject& variant : perOptimiser(study, options.optimisers)) {
      if (!names.insert(variant.name).second) {
        refuse("two projects are named " + variant.name + " (" + split.path + "); their runs would share " +
               (fs::path(options.out) / variant.name).string());
        return std::nullopt;
      }
      projects.push_back(std::move(variant));
    }
  }
  return projects;
}

std::uint64_t seedAt(const StudyOptions& options, int index) {
  return static_cast<std::uint64_t>(options.first_seed) + static_cast<std::uint64_t>(index);
}

fs::path seedDirectory(const fs::path& parent, std::uint64_t seed) {
  return parent / ("seed" + std::to_string(seed));
}

// Refuses (naming it) the first run directory that already exists.
bool refuseExisting(const std::vector<fs::path>& directories) {
  for (const fs::path& directory : directories) {
    if (!fs::exists(directory)) continue;
    refuse(directory.string() + " already exists; remove it or choose another --out");
    return true;
  }
  return false;
}

std::string formatPercent(const std::optional<double>& value) {
  if (!value) return "n/a";
  char text[32];
  std::snprintf(text, sizeof text, "%.3g %%", *value);
  return text;
}

void printProgress(const StudyOptions& options, const std::string& what, const evolution::StudyRun& run) {
  if (options.quiet) return;
  const std::string upright = !run.best.walks_upright ? "n/a" : *run.best.walks_upright ? "yes" : "no";
  std::printf("%s seed %llu: final error %s, upright %s, %.1f s, %llu evaluations (%s)%s\n", what.c_str(),
              static_cast<unsigned long long>(run.summary.seed), formatPercent(run.best.final_error_percent).c_str(),
              upright.c_str(), run.summary.wall_seconds, static_cast<unsigned long long>(run.summary.evaluations),
              std::string(evolution::toString(run.end)).c_str(), run.best.success ? ", success" : "");
  std::fflush(stdout);
}

// One run into `directory`; nullopt (after saying why) when it fails.
std::optional<evolution::StudyRun> runOne(const Project& project, std::uint64_t seed, const fs::path& directory,
                                          const evolution::RunBudget& budget, int threads) {
  auto run = evolution::runStudyRun(evolution::studyProject(project, seed), evolution::RunDirectory{directory},
                                    budget, threads);
  printText(run.diagnostics().toString());
  if (!run) {
    refuse("the run in " + directory.string() + " failed");
    return std::nullopt;
  }
  return std::move(run).value();
}

bool reportWritten(const Diagnostics& written) {
  printText(written.toString());
  return !written.hasErrors();
}

int runProjects(const StudyOptions& options, std::vector<StudyProject>& projects) {
  const fs::path out(options.out);
  std::vector<fs::path> directories;
  for (const StudyProject& project : projects)
    for (int k = 0; k < options.seeds; ++k) directories.push_back(seedDirectory(out / project.name, seedAt(options, k)));
  if (refuseExisting(directories)) return 1;

  const evolution::StudyHeader header = makeHeader(options.arguments);
  std::vector<evolution::ProjectStudy> studies;
  studies.reserve(projects.size());
  for (const StudyProject& project : projects)
    studies.push_back({project.name, project.path, project.budget, project.threads, {}});
  for (std::size_t p = 0; p < projects.size(); ++p) {
    for (int k = 0; k < options.seeds; ++k) {
      const std::uint64_t seed = seedAt(options, k);
      auto run = runOne(projects[p].project, seed, seedDirectory(out / projects[p].name, seed), projects[p].budget,
                        projects[p].threads);
      if (!run) return 1;
      printProgress(options, projects[p].name, *run);
      studies[p].runs.push_back(std::move(*run));
      // Rewritten after every run: a stopped study keeps the table of what it finished.
      if (!reportWritten(evolution::writeStudyResults(out, header, studies))) return 1;
    }
  }
  if (!options.quiet) std::printf("results: %s and %s\n", (out / "results.md").c_str(), (out / "results.json").c_str());
  return 0;
}

int runOperators(const StudyOptions& options, StudyProject& project) {
  const fs::path out(options.out);
  const fs::path root = out / "operators";
  const auto combinations = evolution::allOperatorCombinations();
  std::vector<fs::path> directories;
  for (const auto& combination : combinations)
    for (int k = 0; k < options.seeds; ++k) directories.push_back(seedDirectory(root / combination.name(), seedAt(options, k)));
  if (refuseExisting(directories)) return 1;

  const evolution::StudyHeader header = makeHeader(options.arguments);
  evolution::OperatorStudy study{project.name, project.path, project.budget, project.threads, {}};
  for (const auto& combination : combinations) {
    Project operators_project = project.project;
    operators_project.evolution.ga = combination.appliedTo(operators_project.evolution.ga);
    study.combinations.push_back({combination, {}});
    for (int k = 0; k < options.seeds; ++k) {
      const std::uint64_t seed = seedAt(options, k);
      auto run = runOne(operators_project, seed, seedDirectory(root / combination.name(), seed), project.budget,
                        project.threads);
      if (!run) return 1;
      printProgress(options, project.name + " " + combination.name(), *run);
      study.combinations.back().runs.push_back(std::move(*run));
      if (!reportWritten(evolution::writeOperatorStudy(out, header, study))) return 1;
    }
  }
  if (!options.quiet)
    std::printf("results: %s and %s\n", (out / "operators.md").c_str(), (out / "operators.json").c_str());
  return 0;
}

int runStudy(StudyOptions options) {
  if (options.seeds < 1) return refuse("--seeds must be at least 1, got " + std::to_string(options.seeds));
  if (options.budget_seconds && !validSeconds(*options.budget_seconds))
    return refuse("--budget-seconds must be 0 (unlimited) or more, got " + formatNumber(*options.budget_seconds));
  if (options.max_evaluations && *options.max_evaluations < 1)
    return refuse("--max-evaluations must be at least 1, got " + std::to_string(*options.max_evaluations));
  if (options.threads && *options.threads < 0)
    return refuse("--threads must be 0 (every core) or more, got " + std::to_string(*options.threads));
  if (options.first_seed < 0) return refuse("--first-seed must be 0 or more, got " + std::to_string(options.first_seed));
  if (options.operators && options.projects.size() != 1)
    return refuse("--operators studies one project, got " + std::to_string(options.projects.size()));
  if (options.operators && !options.optimisers.empty())
    return refuse("--operators compares the GA's operators; it cannot be combined with --optimisers");
  if (options.operators && !options.max_evaluations)
    return refuse("--operators needs --max-evaluations (every combination gets the same evaluation budget)");
  if (options.out.empty()) options.out = defaultOutDirectory();

  auto projects = loadProjects(options);
  if (!projects) return 1;
  return options.operators ? runOperators(options, projects->front()) : runProjects(options, *projects);
}

}  // namespace

void registerStudyCommand(CLI::App& app, CommandContext& context) {
  auto options = std::make_shared<StudyOptions>();
  CLI::App* command = app.add_subcommand(
      "study", "Evolve projects over several seeds on a budget and tabulate success, error and uprightness");
  command->add_option("PROJECT", options->projects,
                      "Projects (.gac.json or thesis folder); PROJECT=SECONDS gives one its own time budget")
      ->required();
  command->add_option("--seeds", options->seeds, "Runs per project (seeds --first-seed onwards)")->required();
  command->add_option("--budget-seconds", options->budget_seconds,
                      "Wall-clock budget per run, checked between generations (0 = unlimited, with --max-evaluations)");
  command->add_option("--threads", options->threads, "Worker threads per run (0 = every core; default: the project's)");
  command->add_option("--out", options->out, "Study directory (default: study-YYYYmmdd-HHMMSS)");
  command->add_option("--first-seed", options->first_seed, "Seed of the first run")->capture_default_str();
  command->add_option("--max-evaluations", options->max_evaluations,
                      "Stop a run after the generation in which it reached this many evaluations");
  command->add_flag("--operators", options->operators,
                    "Every selection x crossover x mutation combination on one project (needs --max-evaluations)");
  command
      ->add_option("--optimisers", options->optimisers,
                   "Run every project under each of these optimisers (ga, cmaes), a row each, named PROJECT-OPTIMISER")
      ->delimiter(',')
      ->check(optimiserName());
  command->add_flag("--quiet", options->quiet, "No progress lines");
  command->callback([options, &context] {
    options->arguments = context.arguments;
    context.exit_code = runStudy(*options);
  });
}

}  // namespace gac::cli
