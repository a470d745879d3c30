// MassMatrix's inverse columns are the responses of Bullet's own pass over the tree
// (calcAccelerationDeltasMultiDof) for the samples' characters in random poses: a wrong
// convention (a frame, an offset's direction, the base's axes, the order of the degrees of
// freedom) would put whole entries off, far beyond float rounding.

#include "core/sim/mass_matrix.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "core/io/project_files.hpp"
#include "core/sim/bullet_world.hpp"
#include "core/sim/compile.hpp"

namespace gac::sim {
namespace {

Model sampleModel(const std::string& sample) {
  auto project = io::loadProject(std::filesystem::path(GAC_SOURCE_DIR) / "samples" / sample);
  EXPECT_TRUE(project.ok()) << project.diagnostics().toString();
  auto model = compile(project.value());
  EXPECT_TRUE(model.ok()) << model.diagnostics().toString();
  return std::move(model).value();
}

/// A random pose and random velocities (joints within a radian of zero), then Bullet's forward
/// dynamics, which caches what its pass and MassMatrix read.
void randomPose(btMultiBody& body, std::mt19937& random) {
  std::uniform_real_distribution<float> unit(-1, 1);
  const btVector3 axis = btVector3(unit(random), unit(random), unit(random)) + btVector3(0, 0, 1e-3f);
  body.setWorldToBaseRot(btQuaternion(axis.normalized(), 3 * unit(random)));
  body.setBaseOmega(btVector3(unit(random), unit(random), unit(random)));
  body.setBaseVel(btVector3(unit(random), unit(random), unit(random)));
  for (int link = 0; link < body.getNumLinks(); ++link) {
    if (body.getLink(link).m_dofCount == 0) continue;
    body.setJointPos(link, unit(random));
    body.setJointVel(link, unit(random));
  }
  btAlignedObjectArray<btScalar> scratch_r;
  btAlignedObjectArray<btVector3> scratch_v;
  btAlignedObjectArray<btMatrix3x3> scratch_m;
  body.computeAccelerationsArticulatedBodyAlgorithmMultiDof(0, scratch_r, scratch_v, scratch_m, false, false, false);
}

/// The worst difference between MassMatrix's inverse columns and Bullet's, each relative to
/// the column's largest entry.
double worstColumnError(const btMultiBody& body) {
  MassMatrix mass;
  mass.factor(body);
  const int size = body.getNumDofs() + 6;
  EXPECT_EQ(mass.size(), size);
  btAlignedObjectArray<btScalar> scratch_r;
  btAlignedObjectArray<btVector3> scratch_v;
  double worst = 0;
  for (int k = 0; k < size; ++k) {
    std::vector<btScalar> unit(size, 0), ours(size), bullets(size);
    unit[k] = 1;
    mass.inverseColumn(k, ours.data());
    body.calcAccelerationDeltasMultiDof(unit.data(), bullets.data(), scratch_r, scratch_v);
    double largest = 0;
    for (btScalar b : bullets) largest = std::max(largest, std::abs(double(b)));
    if (largest == 0) {  // a fixed base's own columns
      for (int i = 0; i < size; ++i) EXPECT_EQ(ours[i], 0) << "column " << k << " entry " << i;
      continue;
    }
    for (int i = 0; i < size; ++i) worst = std::max(worst, std::abs(double(ours[i]) - double(bullets[i])) / largest);
  }
  return worst;
}

/// The worst column error over 20 random poses of each multibody of the sample.
double worstOverPoses(const std::string& sample, bool fixed_base = false) {
  const Model model = sampleModel(sample);
  BulletWorld world(model);
  world.build();
  std::mt19937 random(11);
  double worst = 0;
  for (auto& body : world.multibodies) {
    body->setFixedBase(fixed_base);
    for (int pose = 0; pose < 20; ++pose) {
      randomPose(*body, random);
      worst = std::max(worst, worstColumnError(*body));
    }
  }
  return worst;
}

// Float rounding of Bullet's pass is what is left (measured: at most 4e-6, the humanoid).
constexpr double kTolerance = 2e-5;

TEST(MassMatrix, InverseColumnsAreBulletsResponsesForTheHumanoid) {
  EXPECT_LT(worstOverPoses("15dof-humanoid"), kTolerance);
}

// Its feet are welded on (fixed links, no degree of freedom).
TEST(MassMatrix, InverseColumnsAreBulletsResponsesForTheQuadruped) {
  EXPECT_LT(worstOverPoses("quadruped-8dof"), kTolerance);
}

TEST(MassMatrix, InverseColumnsAreBulletsResponsesForTheSevenDof) { EXPECT_LT(worstOverPoses("7dof"), kTolerance); }

// The ball is a multibody without links.
TEST(MassMatrix, InverseColumnsAreBulletsResponsesForTheBallKick) {
  EXPECT_LT(worstOverPoses("7dof-ball-kick"), kTolerance);
}

TEST(MassMatrix, AFixedBaseDoesNotMove) { EXPECT_LT(worstOverPoses("15dof-humanoid", true), kTolerance); }

}  // namespace
}  // namespace gac::sim
