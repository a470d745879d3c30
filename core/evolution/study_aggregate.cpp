#include "core/evolution/study_aggregate.hpp"

#include <algorithm>
#include <cmath>

namespace gac::evolution {

namespace {

ThresholdStats thresholdStats(const std::vector<StudyRun>& runs, std::optional<ThresholdCrossing> StudyRun::*which) {
  ThresholdStats stats;
  std::vector<double> seconds;
  std::vector<double> evaluations;
  for (const StudyRun& run : runs) {
    const auto& crossing = run.*which;
    if (!crossing) continue;
    ++stats.reached;
    seconds.push_back(crossing->seconds);
    evaluations.push_back(static_cast<double>(crossing->evaluations));
  }
  stats.median_seconds = median(seconds);
  stats.median_evaluations = median(evaluations);
  return stats;
}

}  // namespace

std::optional<double> median(std::vector<double> values) {
  std::erase_if(values, [](double value) { return std::isnan(value); });
  if (values.empty()) return std::nullopt;
  std::sort(values.begin(), values.end());
  const std::size_t middle = values.size() / 2;
  if (values.size() % 2 == 1) return values[middle];
  return (values[middle - 1] + values[middle]) / 2.0;
}

StudyAggregate aggregateRuns(const std::vector<StudyRun>& runs) {
  StudyAggregate aggregate;
  aggregate.runs = static_cast<int>(runs.size());
  std::vector<double> errors;
  std::vector<double> contacts;
  std::vector<double> rates;
  for (const StudyRun& run : runs) {
    if (run.best.success) ++aggregate.successes;
    if (run.best.final_error_percent) {
      errors.push_back(*run.best.final_error_percent);
      if (!aggregate.worst_final_error_percent || !(*run.best.final_error_percent <= *aggregate.worst_final_error_percent))
        aggregate.worst_final_error_percent = *run.best.final_error_percent;
    }
    if (run.best.walks_upright) aggregate.upright = aggregate.upright.value_or(0) + (*run.best.walks_upright ? 1 : 0);
    contacts.push_back(run.best.non_foot_ground_contacts);
    rates.push_back(run.summary.evaluations_per_second);
    const double violation = run.best.max_joint_limit_violation_deg;
    if (!(violation <= aggregate.worst_joint_limit_violation_deg)) aggregate.worst_joint_limit_violation_deg = violation;
  }
  aggregate.median_final_error_percent = median(errors);
  aggregate.below_1 = thresholdStats(runs, &StudyRun::below_1);
  aggregate.below_5 = thresholdStats(runs, &StudyRun::below_5);
  aggregate.median_non_foot_ground_contacts = median(contacts);
  aggregate.median_evaluations_per_second = median(rates);
  return aggregate;
}

}  // namespace gac::evolution
