#include "core/model/project_summary.hpp"

#include "core/model/genome_layout.hpp"

namespace gac {

ProjectSummary summarizeProject(const Project& project) {
  ProjectSummary summary;
  summary.name = project.name;
  summary.bodies = project.structure.bodies.size();
  for (const Body& body : project.structure.bodies) {
    if (body.is_static) ++summary.static_bodies;
    else summary.total_mass += body.mass;
  }
  summary.revolute_joints = project.structure.hinges.size();
  summary.fixed_joints = project.structure.fixed_joints.size();
  summary.controlled_joints = project.task.controlled_joints;
  summary.time_steps = project.task.time_steps;
  summary.duration = project.task.duration();
  summary.genome_length = project.task.genomeLength();
  summary.genome_layout = describeGenomeLength(project.task);
  summary.key_poses = project.task.key_poses.size();
  summary.position_goals = project.task.body_position_goals.size() + (project.task.com_position_controlled ? 1 : 0);
  summary.velocity_goals = project.task.body_velocity_goals.size() + (project.task.com_velocity_controlled ? 1 : 0);
  return summary;
}

}  // namespace gac
