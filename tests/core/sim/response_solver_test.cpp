// UnitResponse gives a row the response Bullet's own pass over the tree gives (a unit row bit
// for bit), and ResponseSolver's contact and friction rows move a body as Bullet's solver
// moves it: a chain of boxes thrown sliding and tumbling onto the ground ends where Bullet's
// solver puts it, up to float rounding.

#include "core/sim/response_solver.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "tests/core/sim/box_chain.hpp"

namespace gac::sim {
namespace {

/// The box chain thrown sideways and spinning onto the ground.
test::BoxChainStart thrown() {
  test::BoxChainStart start;
  start.tilt = 1.2f;
  start.height = 1.2f;
  start.velocity = btVector3(2.0f, 0, 0.5f);
  start.spin = btVector3(0.3f, 1.0f, 0);
  start.joint_speeds[0] = 2.0f;
  start.joint_speeds[1] = -1.5f;
  return start;
}

TEST(UnitResponse, GivesTheResponseOfBulletsPassOverTheTree) {
  ResponseSolver solver;
  test::BoxChain chain(solver, false, thrown());
  for (int step = 0; step < 30; ++step) chain.step();
  const btMultiBody& body = chain.body;
  const int size = body.getNumDofs() + 6;
  UnitResponse response;
  response.reset(body);
  btAlignedObjectArray<btScalar> scratch_r;
  btAlignedObjectArray<btVector3> scratch_v;
  std::mt19937 random(7);
  std::uniform_real_distribution<float> entry(-1, 1);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<btScalar> jacobian(size), ours(size), bullets(size);
    for (btScalar& j : jacobian) j = trial % 2 ? entry(random) : (entry(random) > 0 ? entry(random) : 0);
    response.apply(jacobian.data(), ours.data());
    body.calcAccelerationDeltasMultiDof(jacobian.data(), bullets.data(), scratch_r, scratch_v);
    double largest = 0;
    for (btScalar b : bullets) largest = std::max(largest, std::abs(double(b)));
    ASSERT_GT(largest, 0.1);
    for (int i = 0; i < size; ++i)
      EXPECT_NEAR(ours[i], bullets[i], 1e-5 * largest) << "trial " << trial << " dof " << i;
  }
  for (int k = 0; k < size; ++k) {
    std::vector<btScalar> unit(size, 0), ours(size), bullets(size);
    unit[k] = -1;
    response.apply(unit.data(), ours.data());
    body.calcAccelerationDeltasMultiDof(unit.data(), bullets.data(), scratch_r, scratch_v);
    EXPECT_EQ(std::memcmp(ours.data(), bullets.data(), size * sizeof(btScalar)), 0) << "dof " << k;
  }
}

/// The largest difference between two states.
double largestDifference(const std::vector<btScalar>& a, const std::vector<btScalar>& b) {
  double largest = 0;
  for (std::size_t i = 0; i < a.size(); ++i) largest = std::max(largest, std::abs(double(a[i]) - double(b[i])));
  return largest;
}

// Rounding differences grow while boxes tumble on the ground, so the measure of "the same up
// to rounding" is Bullet's solver against itself thrown a millionth faster.
TEST(ResponseSolver, ContactAndFrictionMoveTheChainAsBulletsSolverDoes) {
  ResponseSolver ours_solver;
  btMultiBodyConstraintSolver bullets_solver, nudged_solver;
  test::BoxChainStart nudge = thrown();
  nudge.velocity *= btScalar(1 + 1e-6);
  test::BoxChain ours(ours_solver, true, thrown()), bullets(bullets_solver, true, thrown()),
      nudged(nudged_solver, true, nudge);
  int touching_steps = 0;
  for (int step = 0; step < 240; ++step) {
    ours.step();
    bullets.step();
    nudged.step();
    touching_steps += ours.touching();
  }
  EXPECT_GT(touching_steps, 150);  // most of the second on the ground
  const std::vector<btScalar> a = ours.state();
  const double ours_off = largestDifference(a, bullets.state());
  const double rounding = largestDifference(nudged.state(), bullets.state());
  EXPECT_LT(ours_off, 10 * rounding + 1e-4);
  // Friction stopped the throw: the base slid on, but far less than without it.
  EXPECT_LT(std::abs(a[5]), 0.5);  // base x velocity after a second, thrown at 2
  EXPECT_GT(a[7], 0.0);            // base above the ground
}

}  // namespace
}  // namespace gac::sim
