#include "core/fitness/tolerance_box.hpp"

#include <algorithm>
#include <cmath>

namespace gac::fitness {

namespace {
double outside(double position, double centre, double half_size, bool used) {
  if (!used) return 0.0;
  return std::max(0.0, std::abs(position - centre) - std::abs(half_size));
}
}  // namespace

Vec3 distanceOutsideBox(const Vec3& position, const Vec3& centre, const Vec3& half_sizes, const AxisFlags& use) {
  return {outside(position.x, centre.x, half_sizes.x, use.x), outside(position.y, centre.y, half_sizes.y, use.y),
          outside(position.z, centre.z, half_sizes.z, use.z)};
}

}  // namespace gac::fitness
