// The valuation's own cost per evaluation, next to the physics it values: a 17-body
// character sampled at 30 Hz for 5 s with every kind of term and check switched on.

#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/fitness/valuation.hpp"

namespace {

using namespace gac;
using namespace gac::fitness;

constexpr std::size_t kBodies = 17;

std::vector<PoseSample> humanoidLikeTrajectory() {
  std::vector<PoseSample> samples;
  for (int tick = 0; tick <= 150; ++tick) {
    PoseSample sample;
    sample.time = tick / 30.0;
    for (std::size_t b = 0; b < kBodies; ++b) {
      const double phase = static_cast<double>(b) * 0.3;
      sample.body_positions.push_back({std::sin(sample.time + phase), 1.0 + 0.1 * b, 2.0 * sample.time});
      sample.body_velocities.push_back({std::cos(sample.time + phase), 0.0, 2.0});
      sample.kinetic_energy.push_back(0.5 * (2.0 + b));
    }
    sample.com_position = {0.0, 4.0, 2.0 * sample.time};
    sample.com_velocity = {0.0, 0.0, 2.0};
    samples.push_back(sample);
  }
  return samples;
}

Task everythingOn(const std::vector<std::string>& bodies) {
  Task task;
  for (std::size_t b = 0; b < 4; ++b) {
    PositionGoal goal;
    goal.body = bodies[b];
    goal.target = {0.0, 0.0, 10.0};
    goal.max_distance = {1.0, 2.0, 3.0};
    task.body_position_goals.push_back(goal);
    VelocityGoal velocity;
    velocity.body = bodies[b];
    velocity.max_difference = {5.0, 5.0, 5.0};
    task.body_velocity_goals.push_back(velocity);
  }
  KeyPose pose;
  pose.time = 2.5;
  for (std::size_t b = 0; b < 4; ++b) {
    KeyPoseTarget target;
    target.body = bodies[b];
    target.absolute = false;
    target.position = {0.0, 0.0, 5.0};
    pose.targets.push_back(target);
  }
  task.key_poses.push_back(pose);
  task.com_position_controlled = true;
  task.energy_minimised = true;
  return task;
}

void BM_ValueOneAnimation(benchmark::State& state) {
  std::vector<std::string> bodies;
  for (std::size_t b = 0; b < kBodies; ++b) bodies.push_back("body" + std::to_string(b));
  const auto plan = ValuationPlan::compile(everythingOn(bodies), bodies).value();
  const auto samples = humanoidLikeTrajectory();
  for (auto _ : state) {
    ValuationRun run(plan);
    for (const auto& sample : samples) run.observe(sample);
    benchmark::DoNotOptimize(run.finish(samples.back(), false).fitness);
  }
}
BENCHMARK(BM_ValueOneAnimation)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
