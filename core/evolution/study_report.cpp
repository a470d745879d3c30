#include "core/evolution/study_report.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/evolution/study_aggregate.hpp"
#include "core/io/atomic_write.hpp"
#include "core/model/enum_names.hpp"

namespace gac::evolution {

namespace {

using ordered_json = nlohmann::ordered_json;

ordered_json number(const std::optional<double>& value) {
  return value && std::isfinite(*value) ? ordered_json(*value) : ordered_json(nullptr);
}

ordered_json number(double value) { return number(std::optional<double>(value)); }

ordered_json crossingJson(const std::optional<ThresholdCrossing>& crossing) {
  if (!crossing) return nullptr;
  return ordered_json{{"generation", crossing->generation},
                      {"evaluations", crossing->evaluations},
                      {"seconds", number(crossing->seconds)}};
}

ordered_json budgetJson(const RunBudget& budget) {
  return ordered_json{{"seconds", number(budget.seconds)},
                      {"evaluations", budget.evaluations ? ordered_json(*budget.evaluations) : ordered_json(nullptr)}};
}

ordered_json criteriaJson() {
  return ordered_json{{"success_error_percent", kSuccessErrorPercent},
                      {"close_error_percent", kCloseErrorPercent},
                      {"upright_max_tilt_deg", kUprightMaxTiltDeg},
                      {"joint_limit_tolerance_deg", kJointLimitToleranceDeg}};
}

ordered_json runJson(const StudyRun& run) {
  const GenomeMeasurement& best = run.best;
  return ordered_json{
      {"seed", run.summary.seed},
      {"directory", run.directory.root.string()},
      {"end", std::string(toString(run.end))},
      {"generations", run.summary.generations},
      {"evaluations", run.summary.evaluations},
      {"wall_seconds", number(run.summary.wall_seconds)},
      {"evaluations_per_second", number(run.summary.evaluations_per_second)},
      {"best_fitness", number(run.summary.best_fitness)},
      {"final_error_percent", number(best.final_error_percent)},
      {"below_1_percent", crossingJson(run.below_1)},
      {"below_5_percent", crossingJson(run.below_5)},
      {"non_foot_ground_contacts", best.non_foot_ground_contacts},
      {"max_joint_limit_violation_deg", number(best.max_joint_limit_violation_deg)},
      {"blew_up", best.blew_up},
      {"upright_body", best.upright_body ? ordered_json(*best.upright_body) : ordered_json(nullptr)},
      {"worst_tilt_deg", number(best.worst_tilt_deg)},
      {"walks_upright", best.walks_upright ? ordered_json(*best.walks_upright) : ordered_json(nullptr)},
      {"success", best.success}};
}

ordered_json thresholdJson(const ThresholdStats& stats) {
  return ordered_json{{"reached", stats.reached},
                      {"median_seconds", number(stats.median_seconds)},
                      {"median_evaluations", number(stats.median_evaluations)}};
}

ordered_json aggregateJson(const StudyAggregate& aggregate) {
  return ordered_json{
      {"runs", aggregate.runs},
      {"successes", aggregate.successes},
      {"median_final_error_percent", number(aggregate.median_final_error_percent)},
      {"worst_final_error_percent", number(aggregate.worst_final_error_percent)},
      {"below_1_percent", thresholdJson(aggregate.below_1)},
      {"below_5_percent", thresholdJson(aggregate.below_5)},
      {"upright", aggregate.upright ? ordered_json(*aggregate.upright) : ordered_json(nullptr)},
      {"median_non_foot_ground_contacts", number(aggregate.median_non_foot_ground_contacts)},
      {"worst_joint_limit_violation_deg", number(aggregate.worst_joint_limit_violation_deg)},
      {"median_evaluations_per_second", number(aggregate.median_evaluations_per_second)}};
}

ordered_json runsJson(const std::vector<StudyRun>& runs) {
  ordered_json list = ordered_json::array();
  for (const StudyRun& run : runs) list.push_back(runJson(run));
  return list;
}

void addHeader(ordered_json& json, const StudyHeader& header) {
  json["date"] = header.date;
  json["host"] = header.host;
  json["cores"] = header.cores;
  json["command_line"] = header.command_line;
  json["criteria"] = criteriaJson();
}

std::string dump(const ordered_json& json) {
  return json.dump(2, ' ', false, ordered_json::error_handler_t::replace) + "\n";
}

// Markdown cells.
std::string printf1(const char* format, double value) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}
std::string percent(const std::optional<double>& value) {
  return value && std::isfinite(*value) ? printf1("%.3g", *value) : "-";
}
std::string ratio(int count, int of) { return std::to_string(count) + "/" + std::to_string(of); }
std::string secondsCell(const ThresholdStats& stats, int runs) {
  if (!stats.median_seconds) return "- (0/" + std::to_string(runs) + ")";
  return printf1("%.1f s", *stats.median_seconds) + " (" + ratio(stats.reached, runs) + ")";
}
std::string evaluationsCell(const ThresholdStats& stats) {
  return stats.median_evaluations ? printf1("%.0f", *stats.median_evaluations) : "-";
}
std::string evaluationsCell(const ThresholdStats& stats, int runs) {
  if (!stats.median_evaluations) return "- (0/" + std::to_string(runs) + ")";
  return evaluationsCell(stats) + " (" + ratio(stats.reached, runs) + ")";
}

std::string headerLine(const StudyHeader& header) {
  return header.date + ", host " + header.host + ", " + std::to_string(header.cores) + " cores: `" +
         header.command_line + "`\n";
}

std::string criteriaLine() {
  return "Success: final error < " + printf1("%g", kSuccessErrorPercent) +
         " % and walks upright (no non-foot ground contact, upright body tilted at most " +
         printf1("%g", kUprightMaxTiltDeg) + " deg, joint limits kept within " +
         printf1("%g", kJointLimitToleranceDeg) +
         " deg, no blow-up); without an upright body (n/a): final error < " +
         printf1("%g", kSuccessErrorPercent) + " % and no blow-up. Medians of times and evaluations are over "
         "the runs that got there (how many in brackets).\n";
}

}  // namespace

std::string describeBudget(const RunBudget& budget) {
  std::string text;
  if (budget.seconds) text = printf1("%g s", *budget.seconds);
  if (budget.evaluations) text += (text.empty() ? "" : " or ") + std::to_string(*budget.evaluations) + " evaluations";
  return text.empty() ? "none" : text;
}

std::string formatStudyJson(const StudyHeader& header, const std::vector<ProjectStudy>& projects) {
  ordered_json json;
  json["format"] = "gac-study-results";
  json["format_version"] = 1;
  addHeader(json, header);
  json["projects"] = ordered_json::array();
  for (const ProjectStudy& project : projects)
    json["projects"].push_back(ordered_json{{"name", project.name},
                                            {"path", project.path},
                                            {"budget", budgetJson(project.budget)},
                                            {"threads", project.threads},
                                            {"runs", runsJson(project.runs)},
                                            {"aggregate", aggregateJson(aggregateRuns(project.runs))}});
  return dump(json);
}

std::string formatStudyMarkdown(const StudyHeader& header, const std::vector<ProjectStudy>& projects) {
  std::ostringstream text;
  text << "# gac study\n\n" << headerLine(header) << "\n";
  text << "| project | seeds | success | median final error % | worst final error % | median time to < 1 % "
          "| median evaluations to < 1 % | upright | median non-foot contacts | worst joint-limit violation deg "
          "| median evaluations/s | budget |\n";
  text << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const ProjectStudy& project : projects) {
    const StudyAggregate aggregate = aggregateRuns(project.runs);
    text << "| " << project.name << " | " << aggregate.runs << " | " << ratio(aggregate.successes, aggregate.runs)
         << " | " << percent(aggregate.median_final_error_percent) << " | "
         << percent(aggregate.worst_final_error_percent) << " | " << secondsCell(aggregate.below_1, aggregate.runs)
         << " | " << evaluationsCell(aggregate.below_1) << " | "
         << (aggregate.upright ? ratio(*aggregate.upright, aggregate.runs) : "n/a") << " | "
         << (aggregate.median_non_foot_ground_contacts ? printf1("%g", *aggregate.median_non_foot_ground_contacts)
                                                       : "-")
         << " | " << printf1("%.2f", aggregate.worst_joint_limit_violation_deg) << " | "
         << (aggregate.median_evaluations_per_second ? printf1("%.1f", *aggregate.median_evaluations_per_second)
                                                     : "-")
         << " | " << describeBudget(project.budget) << " |\n";
  }
  text << "\n" << criteriaLine();
  return text.str();
}

Diagnostics writeStudyResults(const std::filesystem::path& directory, const StudyHeader& header,
                              const std::vector<ProjectStudy>& projects) {
  Diagnostics diagnostics = io::writeFileAtomically(directory / "results.json", formatStudyJson(header, projects));
  diagnostics.append(io::writeFileAtomically(directory / "results.md", formatStudyMarkdown(header, projects)));
  return diagnostics;
}

std::string formatOperatorStudyJson(const StudyHeader& header, const OperatorStudy& study) {
  ordered_json json;
  json["format"] = "gac-operator-study";
  json["format_version"] = 1;
  addHeader(json, header);
  json["project"] = ordered_json{{"name", study.name}, {"path", study.path}};
  json["budget"] = budgetJson(study.budget);
  json["threads"] = study.threads;
  json["combinations"] = ordered_json::array();
  for (const CombinationStudy& combination : study.combinations)
    json["combinations"].push_back(
        ordered_json{{"name", combination.combination.name()},
                     {"selection", std::string(toString(combination.combination.selection))},
                     {"crossover", std::string(toString(combination.combination.crossover))},
                     {"mutation", std::string(toString(combination.combination.mutation))},
                     {"runs", runsJson(combination.runs)},
                     {"aggregate", aggregateJson(aggregateRuns(combination.runs))}});
  return dump(json);
}

std::string formatOperatorStudyMarkdown(const StudyHeader& header, const OperatorStudy& study) {
  std::ostringstream text;
  text << "# gac study --operators: " << study.name << "\n\n" << headerLine(header) << "\n";
  text << "Budget " << describeBudget(study.budget) << " per run.\n\n";
  text << "| selection | crossover | mutation | seeds | median final error % at the budget "
          "| median evaluations to < 5 % | median evaluations to < 1 % | success |\n";
  text << "|---|---|---|---|---|---|---|---|\n";
  for (const CombinationStudy& combination : study.combinations) {
    const StudyAggregate aggregate = aggregateRuns(combination.runs);
    text << "| " << toString(combination.combination.selection) << " | " << toString(combination.combination.crossover)
         << " | " << toString(combination.combination.mutation) << " | " << aggregate.runs << " | "
         << percent(aggregate.median_final_error_percent) << " | "
         << evaluationsCell(aggregate.below_5, aggregate.runs) << " | "
         << evaluationsCell(aggregate.below_1, aggregate.runs) << " | "
         << ratio(aggregate.successes, aggregate.runs) << " |\n";
  }
  text << "\n" << criteriaLine();
  return text.str();
}

Diagnostics writeOperatorStudy(const std::filesystem::path& directory, const StudyHeader& header,
                               const OperatorStudy& study) {
  Diagnostics diagnostics =
      io::writeFileAtomically(directory / "operators.json", formatOperatorStudyJson(header, study));
  diagnostics.append(io::writeFileAtomically(directory / "operators.md", formatOperatorStudyMarkdown(header, study)));
  return diagnostics;
}

}  // namespace gac::evolution
