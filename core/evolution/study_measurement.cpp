#include "core/evolution/study_measurement.hpp"

#include <cmath>

#include "core/evolution/upright.hpp"

namespace gac::evolution {

bool walksUpright(int non_foot_ground_contacts, double worst_tilt_deg, double max_joint_limit_violation_deg,
                  bool blew_up) {
  // Written so that a NaN tilt or violation fails.
  return non_foot_ground_contacts == 0 && worst_tilt_deg <= kUprightMaxTiltDeg &&
         max_joint_limit_violation_deg <= kJointLimitToleranceDeg && !blew_up;
}

bool isSuccess(const std::optional<double>& final_error_percent, const std::optional<bool>& walks_upright,
               bool blew_up) {
  const bool close = final_error_percent && *final_error_percent < kSuccessErrorPercent;
  if (walks_upright) return close && *walks_upright;
  return close && !blew_up;
}

GenomeMeasurement measureGenome(const fitness::AnimationProblem& problem, std::span<const double> genome) {
  auto state = problem.makeState();
  fitness::EvaluationRequest request;
  request.record_trajectory = true;
  const fitness::AnimationEvaluation evaluation = problem.evaluate(genome, *state, request);

  GenomeMeasurement measurement;
  measurement.final_error_percent = evaluation.valuation.final_error_percent;
  measurement.non_foot_ground_contacts = evaluation.simulation.non_foot_ground_contacts;
  measurement.max_joint_limit_violation_deg = evaluation.simulation.max_joint_limit_violation_deg;
  measurement.blew_up = evaluation.simulation.blew_up || evaluation.valuation.blew_up;
  if (const auto body = uprightBodyFor(problem.model(), problem.plan())) {
    measurement.upright_body = problem.model().bodies[static_cast<std::size_t>(*body)].name;
    measurement.worst_tilt_deg =
        evaluation.simulation.trajectory ? worstTiltDegrees(*evaluation.simulation.trajectory, *body) : NAN;
    measurement.walks_upright =
        walksUpright(measurement.non_foot_ground_contacts, *measurement.worst_tilt_deg,
                     measurement.max_joint_limit_violation_deg, measurement.blew_up);
  }
  measurement.success = isSuccess(measurement.final_error_percent, measurement.walks_upright, measurement.blew_up);
  return measurement;
}

}  // namespace gac::evolution
