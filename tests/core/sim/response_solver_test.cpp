// UnitResponse gives a row the response Bullet's own pass over the tree gives (up to float
// rounding: its columns come from our own mass matrix), and ResponseSolver's contact and
// friction rows move a body as Bullet's solver moves it: a chain of boxes thrown sliding and
// tumbling onto the ground ends where Bullet's solver puts it, up to float rounding.

#include "core/sim/response_solver.hpp"

#include <algorithm>
#include <cmath>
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

/// A ResponseSolver that checks, in every solve, the responses it gives `body`'s rows against
/// Bullet's pass over the tree, for unit and random Jacobians.
class CheckingSolver : public ResponseSolver {
 public:
  const btMultiBody* body = nullptr;
  double worst = 0;  // the largest difference, relative to the largest entry of Bullet's response
  int checks = 0;

 protected:
  void convertContacts(btPersistentManifold** manifolds, int count, const btContactSolverInfo& info) override {
    ResponseSolver::convertContacts(manifolds, count, info);
    UnitResponse& response = responseOf(*body);
    const int size = body->getNumDofs() + 6;
    std::uniform_real_distribution<float> entry(-1, 1);
    for (int trial = 0; trial < size + 10; ++trial) {
      std::vector<btScalar> jacobian(size, 0), ours(size), bullets(size);
      if (trial < size) jacobian[trial] = trial % 2 ? 1 : -1;
      else
        for (btScalar& j : jacobian) j = trial % 2 ? entry(random_) : (entry(random_) > 0 ? entry(random_) : 0);
      response.apply(jacobian.data(), ours.data());
      body->calcAccelerationDeltasMultiDof(jacobian.data(), bullets.data(), scratch_r_, scratch_v_);
      double largest = 0;
      for (btScalar b : bullets) largest = std::max(largest, std::abs(double(b)));
      EXPECT_GT(largest, 1e-3);
      for (int i = 0; i < size; ++i) worst = std::max(worst, std::abs(double(ours[i]) - double(bullets[i])) / largest);
      ++checks;
    }
  }

 private:
  std::mt19937 random_{7};
  btAlignedObjectArray<btScalar> scratch_r_;
  btAlignedObjectArray<btVector3> scratch_v_;
};

TEST(UnitResponse, GivesTheResponseOfBulletsPassOverTheTree) {
  CheckingSolver solver;
  test::BoxChain chain(solver, true, thrown());
  solver.body = &chain.body;
  for (int step = 0; step < 60; ++step) chain.step();
  EXPECT_GT(solver.checks, 60 * 10);
  EXPECT_LT(solver.worst, 2e-5);  // float rounding (measured: 2.8e-6)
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
