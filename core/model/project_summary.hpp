#pragma once
// The headline numbers of a project, as `gac info` shows them.

#include <string>
#include <vector>

#include "core/model/project.hpp"

namespace gac {

struct ProjectSummary {
  std::string name;
  std::size_t bodies = 0;
  std::size_t static_bodies = 0;
  std::size_t revolute_joints = 0;            // = degrees of freedom of the joints
  std::size_t fixed_joints = 0;
  std::vector<std::string> controlled_joints;
  std::vector<double> time_steps;             // seconds
  double duration = 0.0;                      // seconds
  std::size_t genome_length = 0;              // core/model/genome_layout.hpp
  std::string genome_layout;                  // how the length comes about (describeGenomeLength)
  double total_mass = 0.0;                    // kg, bodies that move (static ones excluded)
  std::size_t key_poses = 0;
  std::size_t position_goals = 0;             // body goals, plus one if the COM is controlled
  std::size_t velocity_goals = 0;
};

/// Counts and totals of `project`.
ProjectSummary summarizeProject(const Project& project);

}  // namespace gac
