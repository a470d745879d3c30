#include "core/fitness/valuation.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "core/fitness/tolerance_box.hpp"
#include "core/util/vec_math.hpp"

namespace gac::fitness {

namespace {

Vec3 bodyPosition(const PoseSample& sample, std::size_t body) {
  return body == kCentreOfMass ? sample.com_position : sample.body_positions[body];
}

Vec3 bodyVelocity(const PoseSample& sample, std::size_t body) {
  return body == kCentreOfMass ? sample.com_velocity : sample.body_velocities[body];
}

Vec3 targetCentre(const PositionTarget& target, const PoseSample& start) {
  return target.absolute ? target.target : bodyPosition(start, target.body) + target.target;
}

double weightedKineticEnergy(const ValuationPlan& plan, const PoseSample& sample) {
  double total = 0.0;
  const std::size_t count = std::min(plan.energy_weights.size(), sample.kinetic_energy.size());
  for (std::size_t body = 0; body < count; ++body) total += plan.energy_weights[body] * sample.kinetic_energy[body];
  return total;
}

bool isFiniteSample(const PoseSample& sample) {
  auto finite = [](const Vec3& v) { return isFinite(v); };
  return std::isfinite(sample.time) && isFinite(sample.com_position) && isFinite(sample.com_velocity) &&
         std::all_of(sample.body_positions.begin(), sample.body_positions.end(), finite) &&
         std::all_of(sample.body_velocities.begin(), sample.body_velocities.end(), finite) &&
         std::all_of(sample.kinetic_energy.begin(), sample.kinetic_energy.end(),
                     [](double e) { return std::isfinite(e); });
}

}  // namespace

ValuationRun::ValuationRun(const ValuationPlan& plan) : plan_(plan), reached_(plan.targets.size()) {
  result_.terms.assign(plan.term_names.size(), 0.0);
}

void ValuationRun::start(const PoseSample& sample) {
  if (sample.body_positions.size() < plan_.body_count || sample.body_velocities.size() < plan_.body_count)
    throw std::invalid_argument("PoseSample has fewer bodies than the valuation plan");
  if ((!plan_.upright.empty() && sample.body_up_axes.size() < plan_.body_count) ||
      (!plan_.may_touch_ground.empty() && sample.ground_contact.size() < plan_.body_count))
    throw std::invalid_argument("PoseSample lacks the up axes or ground contacts the fall check needs");
  start_ = sample;
  paths_.assign(plan_.path_limits.size(), DesiredPath{});
  for (std::size_t i = 0; i < plan_.path_limits.size(); ++i) {
    const PathLimit& limit = plan_.path_limits[i];
    const Vec3 origin = bodyPosition(sample, limit.body);
    for (int axis = 0; axis < 3; ++axis) {
      if (limit.waypoints[axis].empty()) continue;
      paths_[i].addWaypoint(axis, {sample.time, component(origin, axis)});
      for (const auto& point : limit.waypoints[axis])
        paths_[i].addWaypoint(axis, {point.time, point.absolute ? point.value : component(origin, axis) + point.value});
    }
  }
  next_check_time_ = sample.time + plan_.penalty_check_interval;
  if (!isFiniteSample(sample)) non_finite_ = true;
  previous_ = sample;
}

bool ValuationRun::observe(const PoseSample& sample) {
  if (result_.aborted || non_finite_ || ended_) return false;
  if (!previous_) {
    start(sample);
    return !non_finite_;
  }
  if (!isFiniteSample(sample)) {
    non_finite_ = true;  // valued as a blow-up; nothing more to learn from this animation
    return false;
  }
  sampleKeyPoses(*previous_, sample);
  integrateEnergy(*previous_, sample);
  *previous_ = sample;
  if (sample.time + kSameInstant >= next_check_time_) {
    while (next_check_time_ <= sample.time + kSameInstant) next_check_time_ += plan_.penalty_check_interval;
    last_check_time_ = sample.time;
    return checkLimits(sample, false);
  }
  return true;
}

void ValuationRun::sampleKeyPoses(const PoseSample& previous, const PoseSample& current) {
  for (std::size_t i = 0; i < plan_.targets.size(); ++i) {
    const PositionTarget& target = plan_.targets[i];
    if (target.is_final || reached_[i] || target.time > current.time + kSameInstant) continue;
    const double span = current.time - previous.time;
    const double fraction = span > 0.0 ? std::clamp((target.time - previous.time) / span, 0.0, 1.0) : 1.0;
    reached_[i] = lerp(bodyPosition(previous, target.body), bodyPosition(current, target.body), fraction);
  }
}

void ValuationRun::integrateEnergy(const PoseSample& previous, const PoseSample& current) {
  if (!plan_.energy_minimised) return;
  const double dt = current.time - previous.time;
  energy_ += 0.5 * (weightedKineticEnergy(plan_, previous) + weightedKineticEnergy(plan_, current)) * dt;
}

bool ValuationRun::checkLimits(const PoseSample& sample, bool at_end) {
  // At the end, axes checked during the motion count again only if no regular check
  // happened at this very instant.
  const bool include_regular = !at_end || std::abs(last_check_time_ - sample.time) > kSameInstant;
  if (positionLimitsExceeded(sample, include_regular, at_end)) {
    if (plan_.penalty_mode == PenaltyMode::Abort) {
      abort(sample.time, plan_.path_penalty_term);
      return false;
    }
    ++result_.path_violations;
  }
  if (velocityLimitsExceeded(sample, include_regular)) {
    if (plan_.penalty_mode == PenaltyMode::Abort) {
      abort(sample.time, *plan_.velocity_penalty_term);
      return false;
    }
    ++result_.velocity_violations;
  }
  if (plan_.fall_penalty_term && include_regular && fallen(sample)) {
    if (!result_.fell_at) result_.fell_at = sample.time;
    if (plan_.penalty_mode == PenaltyMode::Abort) {
      abort(sample.time, *plan_.fall_penalty_term);
      return false;
    }
    ++result_.fall_violations;
    if (plan_.end_when_fallen && !at_end) {
      result_.fall_violations += checksAfter(sample.time);
      ended_ = true;
      return false;
    }
  }
  return true;
}

bool ValuationRun::fallen(const PoseSample& sample) const {
  for (const UprightCheck& check : plan_.upright) {
    if (sample.body_up_axes[check.body].y < check.min_up_y) return true;
    if (check.min_height > 0.0 && sample.body_positions[check.body].y < check.min_height) return true;
  }
  for (std::size_t body = 0; body < plan_.may_touch_ground.size(); ++body)
    if (sample.ground_contact[body] && !plan_.may_touch_ground[body]) return true;
  return false;
}

// The checks a full animation would still make after a regular check at `time`: the regular
// ones up to the end, and the end's own unless a regular check falls on the end.
int ValuationRun::checksAfter(double time) const {
  const double end = start_.time + plan_.duration;
  int checks = 0;
  double last = time;
  for (double t = next_check_time_; t <= end + kSameInstant; t += plan_.penalty_check_interval) {
    ++checks;
    last = t;
  }
  if (std::abs(last - end) > kSameInstant) ++checks;
  return checks;
}

bool ValuationRun::positionLimitsExceeded(const PoseSample& sample, bool regular_axes, bool end_axes) const {
  for (std::size_t i = 0; i < plan_.path_limits.size(); ++i) {
    const PathLimit& limit = plan_.path_limits[i];
    const Vec3 offset = bodyPosition(sample, limit.body) - paths_[i].at(sample.time);
    for (int axis = 0; axis < 3; ++axis) {
      const bool checked = (regular_axes && component(limit.during_motion, axis)) ||
                           (end_axes && component(limit.at_end, axis));
      if (checked && std::abs(component(offset, axis)) > component(limit.max_distance, axis)) return true;
    }
  }
  return false;
}

bool ValuationRun::velocityLimitsExceeded(const PoseSample& sample, bool regular_axes) const {
  if (!regular_axes) return false;
  const double fraction = std::clamp((sample.time - start_.time) / plan_.duration, 0.0, 1.0);
  for (const auto& target : plan_.velocity_targets) {
    // The desired velocity moves linearly from the start's to the goal's, like the path.
    const Vec3 desired = lerp(bodyVelocity(start_, target.body), target.velocity, fraction);
    const Vec3 difference = bodyVelocity(sample, target.body) - desired;
    for (int axis = 0; axis < 3; ++axis) {
      const double max_difference = component(target.max_difference, axis);
      if (max_difference > 0.0 && std::abs(component(difference, axis)) > max_difference) return true;
    }
  }
  return false;
}

void ValuationRun::abort(double time, std::size_t term) {
  result_.aborted = true;
  const double survived = std::clamp((time - start_.time) / plan_.duration, 0.0, 1.0);
  result_.terms[term] = kAbortPenalty + (1.0 - survived) * kAbortPenalty;
}

Valuation ValuationRun::finish(const PoseSample& last, bool blew_up) {
  if (!previous_) observe(last);
  if (!result_.aborted && !non_finite_ && !ended_ && last.time > previous_->time + kSameInstant) observe(last);
  if (!result_.aborted && !non_finite_ && !ended_) checkLimits(*previous_, true);
  const PoseSample& end = *previous_;
  result_.end_time = end.time;

  for (std::size_t i = 0; i < plan_.targets.size(); ++i) {
    const PositionTarget& target = plan_.targets[i];
    const Vec3 reached = reached_[i] ? *reached_[i] : bodyPosition(end, target.body);
    const Vec3 outside = distanceOutsideBox(reached, targetCentre(target, start_), target.tolerance, target.use);
    result_.terms[i] = length(outside) / plan_.standard_distance;
  }
  for (std::size_t i = 0; i < plan_.velocity_targets.size(); ++i) {
    const VelocityTarget& target = plan_.velocity_targets[i];
    result_.terms[plan_.targets.size() + i] =
        length(bodyVelocity(end, target.body) - target.velocity) / plan_.standard_velocity;
  }
  if (!result_.aborted) {
    result_.terms[plan_.path_penalty_term] = result_.path_violations * plan_.penalty_per_violation;
    if (plan_.velocity_penalty_term)
      result_.terms[*plan_.velocity_penalty_term] = result_.velocity_violations * plan_.penalty_per_violation;
    if (plan_.fall_penalty_term)
      result_.terms[*plan_.fall_penalty_term] = result_.fall_violations * plan_.fall_penalty_per_violation;
  }
  if (plan_.energy_term) result_.terms[*plan_.energy_term] = energy_ / plan_.standard_energy;

  const bool finite = std::all_of(result_.terms.begin(), result_.terms.end(), [](double t) { return std::isfinite(t); });
  if (blew_up || non_finite_ || !finite) {
    result_.blew_up = true;
    std::fill(result_.terms.begin(), result_.terms.end(), 0.0);
    result_.terms[plan_.blow_up_term] = kBlowUpFitness;
    result_.fitness = kBlowUpFitness;
    result_.final_error_percent.reset();
    return result_;
  }
  result_.fitness = std::accumulate(result_.terms.begin(), result_.terms.end(), 0.0);
  result_.final_error_percent = finalErrorPercent(plan_, start_, end);
  return result_;
}

Valuation valueTrajectory(const ValuationPlan& plan, const std::vector<PoseSample>& samples, bool blew_up) {
  if (samples.empty()) throw std::invalid_argument("valueTrajectory needs at least the start sample");
  ValuationRun run(plan);
  for (const auto& sample : samples)
    if (!run.observe(sample)) break;
  return run.finish(samples.back(), blew_up);
}

std::optional<double> finalErrorPercent(const ValuationPlan& plan, const PoseSample& start, const PoseSample& last) {
  double error = 0.0;
  double distance = 0.0;
  bool any = false;
  for (const auto& target : plan.targets) {
    if (!target.is_final) continue;
    any = true;
    const Vec3 centre = targetCentre(target, start);
    error += length(distanceOutsideBox(bodyPosition(last, target.body), centre, target.tolerance, target.use));
    distance += length(maskAxes(centre - bodyPosition(start, target.body), target.use));
  }
  if (!any) return std::nullopt;
  if (distance <= 0.0) distance = plan.standard_distance;
  return 100.0 * error / distance;
}

}  // namespace gac::fitness
