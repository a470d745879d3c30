#include "core/io/summary_json.hpp"

#include <nlohmann/json.hpp>

namespace gac::io {

std::string summaryToJson(const ProjectSummary& summary, const std::string& path) {
  const nlohmann::ordered_json json{{"name", summary.name},
                                    {"path", path},
                                    {"bodies", summary.bodies},
                                    {"static_bodies", summary.static_bodies},
                                    {"revolute_joints", summary.revolute_joints},
                                    {"fixed_joints", summary.fixed_joints},
                                    {"dof", summary.revolute_joints},
                                    {"controlled_joints", summary.controlled_joints},
                                    {"time_steps", summary.time_steps},
                                    {"duration", summary.duration},
                                    {"genome_length", summary.genome_length},
                                    {"total_mass", summary.total_mass},
                                    {"position_goals", summary.position_goals},
                                    {"velocity_goals", summary.velocity_goals},
                                    {"key_poses", summary.key_poses}};
  return json.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

}  // namespace gac::io
