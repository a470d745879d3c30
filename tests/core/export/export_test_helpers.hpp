#pragma once
// Shared by the export tests: a project (a sample or a tiny inline one) simulated with a
// random genome, its trajectory recorded as `gac export` records it.

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "core/export/animation_recording.hpp"
#include "core/fitness/animation_problem.hpp"
#include "core/io/project_files.hpp"
#include "core/sim/random_genome.hpp"

namespace gac::exports::test {

struct RecordedAnimation {
  Project project;
  std::shared_ptr<const fitness::AnimationProblem> problem;
  Recording recording;
  const sim::Model& model() const { return problem->model(); }
  const sim::Trajectory& trajectory() const { return recording.trajectory; }
};

inline RecordedAnimation recordProject(Project project, std::uint64_t seed, RecordingOptions options = {}) {
  RecordedAnimation animation;
  animation.project = std::move(project);
  auto problem = fitness::AnimationProblem::create(animation.project);
  if (!problem) throw std::runtime_error(problem.diagnostics().toString());
  animation.problem = problem.value();
  const auto genome = sim::randomGenome(animation.problem->dimension(), seed);
  animation.recording = recordAnimation(*animation.problem, genome, options);
  return animation;
}

inline Project loadSample(const std::string& name) {
  auto project = io::loadProject(std::string(GAC_SOURCE_DIR) + "/samples/" + name);
  if (!project) throw std::runtime_error(project.diagnostics().toString());
  return std::move(project).value();
}

}  // namespace gac::exports::test
