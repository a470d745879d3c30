#include "core/sim/model.hpp"

namespace gac::sim {

std::optional<int> Model::findBody(const std::string& name) const {
  for (std::size_t i = 0; i < bodies.size(); ++i)
    if (bodies[i].name == name) return static_cast<int>(i);
  return std::nullopt;
}

std::optional<int> Model::findHinge(const std::string& name) const {
  for (std::size_t i = 0; i < hinges.size(); ++i)
    if (hinges[i].name == name) return static_cast<int>(i);
  return std::nullopt;
}

}  // namespace gac::sim
