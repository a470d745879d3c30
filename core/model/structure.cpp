#include "core/model/structure.hpp"

namespace gac {

namespace {
template <typename Items>
std::optional<std::size_t> findByName(const Items& items, const std::string& name) {
  for (std::size_t i = 0; i < items.size(); ++i)
    if (items[i].name == name) return i;
  return std::nullopt;
}
}  // namespace

std::optional<std::size_t> Structure::findBody(const std::string& name) const { return findByName(bodies, name); }
std::optional<std::size_t> Structure::findHinge(const std::string& name) const { return findByName(hinges, name); }

}  // namespace gac
