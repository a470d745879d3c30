#pragma once
// `gac study`'s numbers over the seeds of one project (or one operator combination).

#include <optional>
#include <vector>

#include "core/evolution/study_run.hpp"

namespace gac::evolution {

/// How many runs went below a threshold, and the medians over those that did.
struct ThresholdStats {
  int reached = 0;
  std::optional<double> median_seconds;      // none when no run got there
  std::optional<double> median_evaluations;
};

struct StudyAggregate {
  int runs = 0;
  int successes = 0;
  std::optional<double> median_final_error_percent;  // over the runs that have one
  std::optional<double> worst_final_error_percent;
  ThresholdStats below_1;
  ThresholdStats below_5;
  std::optional<int> upright;                        // runs that walk upright; none: not applicable
  std::optional<double> median_non_foot_ground_contacts;
  double worst_joint_limit_violation_deg = 0.0;
  std::optional<double> median_evaluations_per_second;
};

/// The median (the mean of the two middle values for an even count), NaNs left out; none
/// when nothing is left.
std::optional<double> median(std::vector<double> values);

StudyAggregate aggregateRuns(const std::vector<StudyRun>& runs);

}  // namespace gac::evolution
