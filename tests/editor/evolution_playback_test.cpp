// Playing recorded animations and reading genes in real units.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/io/project_files.hpp"
#include "core/sim/compile.hpp"
#include "editor/evolution/gene_layout.hpp"
#include "editor/evolution/trajectory_playback.hpp"

namespace gac::editor {
namespace {

Structure twoBodies() {
  Structure structure;
  structure.bodies.resize(2);
  structure.bodies[0].name = "a";
  structure.bodies[1].name = "b";
  return structure;
}

sim::SimFrame frameAt(double time, Vec3 a, Vec3 b, Quat qb = {}) {
  sim::SimFrame frame;
  frame.time = time;
  frame.positions = {a, b};
  frame.orientations = {Quat{}, qb};
  return frame;
}

TEST(TrajectoryPlayback, InterpolatesBetweenFramesByBodyName) {
  sim::Trajectory trajectory;
  trajectory.body_names = {"b", "a"};  // another order than the structure's
  trajectory.frames = {frameAt(0.0, {0, 0, 0}, {10, 0, 0}), frameAt(0.5, {2, 0, 0}, {10, 4, 0})};
  EXPECT_DOUBLE_EQ(trajectoryDuration(trajectory), 0.5);
  auto placements = sampleTrajectory(trajectory, twoBodies(), 0.125);
  ASSERT_EQ(placements.size(), 2u);
  EXPECT_DOUBLE_EQ(placements[0].position.x, 10.0);  // "a" is the trajectory's second body
  EXPECT_DOUBLE_EQ(placements[0].position.y, 1.0);
  EXPECT_DOUBLE_EQ(placements[1].position.x, 0.5);
  // Past the end: the last frame.
  placements = sampleTrajectory(trajectory, twoBodies(), 7.0);
  EXPECT_DOUBLE_EQ(placements[1].position.x, 2.0);
}

TEST(TrajectoryPlayback, OrientationsStayUnitQuaternionsHalfway) {
  sim::Trajectory trajectory;
  trajectory.body_names = {"a", "b"};
  const double s = std::sqrt(0.5);
  trajectory.frames = {frameAt(0.0, {}, {}), frameAt(1.0, {}, {}, Quat{0.0, s, 0.0, s})};  // 90 deg about y
  auto placements = sampleTrajectory(trajectory, twoBodies(), 0.5);
  ASSERT_EQ(placements.size(), 2u);
  const Quat q = placements[1].orientation;
  EXPECT_NEAR(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z, 1.0, 1e-12);
  EXPECT_NEAR(2.0 * std::acos(q.w), std::numbers::pi / 4.0, 1e-12);  // 45 deg
  EXPECT_NEAR(q.x, 0.0, 1e-12);
}

TEST(TrajectoryPlayback, AStructureWithABodyTheAnimationLacksGetsNoPlacements) {
  sim::Trajectory trajectory;
  trajectory.body_names = {"a"};
  trajectory.frames = {frameAt(0.0, {}, {})};
  EXPECT_TRUE(sampleTrajectory(trajectory, twoBodies(), 0.0).empty());
}

TEST(PlaybackClock, LoopsWhilePlayingAndHoldsAScrubbedTime) {
  PlaybackClock clock;
  clock.speed = 2.0;
  clock.advance(1.0, 5.0);
  EXPECT_DOUBLE_EQ(clock.time, 2.0);
  clock.advance(2.0, 5.0);
  EXPECT_DOUBLE_EQ(clock.time, 1.0);  // 6 s wraps to 1 s
  clock.playing = false;
  clock.time = 5.0;
  clock.advance(1.0, 5.0);
  EXPECT_DOUBLE_EQ(clock.time, 5.0);  // the last frame stays shown
  clock.advance(1.0, 0.0);
  EXPECT_DOUBLE_EQ(clock.time, 0.0);
}

TEST(GeneLayout, NamesTheGaitControllersSharedFrequencyOffsetsAndGains) {
  auto project = io::loadProject(std::string(GAC_SOURCE_DIR) + "/samples/3dof/3dof.gac.json");
  ASSERT_TRUE(project.ok()) << project.diagnostics().toString();
  ASSERT_EQ(project.value().task.controller.kind, ControllerKind::Gait);
  auto model = sim::compile(project.value());
  ASSERT_TRUE(model.ok()) << model.diagnostics().toString();
  const auto genes = describeGenes(model.value());
  // abdomen and left hip drive (the right hip mirrors the left): 1 + 2 x 3 + 2 x 4 gains.
  ASSERT_EQ(genes.size(), 15u);
  EXPECT_EQ(genes[0].kind, GeneKind::Frequency);
  EXPECT_EQ(genes[0].joint, "every joint");
  EXPECT_EQ(genes[5].kind, GeneKind::Offset);
  EXPECT_EQ(genes[5].joint, "left_hip_pitch");
  EXPECT_DOUBLE_EQ(genes[5].min, -30.0);  // the hip's limits
  EXPECT_DOUBLE_EQ(genes[5].max, 90.0);
  EXPECT_EQ(genes[13].kind, GeneKind::Gain);
  EXPECT_EQ(genes[13].signal, "speed_error");
  EXPECT_EQ(genes[13].joint, "left_hip_pitch");
  EXPECT_EQ(genes[14].signal, "com_offset");
  EXPECT_DOUBLE_EQ(geneToRealUnits(genes[13], 0.75), 0.5);  // gains span [-1, 1]
  EXPECT_STREQ(geneUnit(GeneKind::Gain), "");
}

TEST(GeneLayout, NamesEveryGeneAndConvertsToRealUnits) {
  auto project = io::loadProject(std::string(GAC_SOURCE_DIR) + "/samples/3dof/3dof.gac.json");
  ASSERT_TRUE(project.ok()) << project.diagnostics().toString();
  project.value().task.time_steps = {2.0, 3.0};  // the same 5 s in two steps
  project.value().task.controller = ControllerSettings{};  // the thesis controller's layout
  project.value().evolution.ga.gene_ranges.amplitude_deg = {10.0, 50.0};
  project.value().evolution.ga.genotype_dimension = 0;  // derived from the task
  auto model = sim::compile(project.value());
  ASSERT_TRUE(model.ok()) << model.diagnostics().toString();
  const auto genes = describeGenes(model.value());
  const std::size_t joints = project.value().task.controlled_joints.size();
  ASSERT_EQ(genes.size(), joints * 3 * 2);
  for (std::size_t i = 0; i < genes.size(); ++i) EXPECT_EQ(genes[i].index, i);
  // Layout of core/sim/controller.hpp: (step * joints + joint) * 3 + k.
  const GeneInfo& gene = genes[(1 * joints + 1) * 3 + 2];
  EXPECT_EQ(gene.step, 1u);
  EXPECT_EQ(gene.joint_slot, 1u);
  EXPECT_EQ(gene.joint, project.value().task.controlled_joints[1]);
  EXPECT_EQ(gene.kind, GeneKind::Phase);
  const GeneInfo& amplitude = genes[0];
  if (!project.value().evolution.ga.joint_gene_ranges.contains(amplitude.joint)) {
    EXPECT_NEAR(amplitude.min, 10.0, 1e-9);
    EXPECT_NEAR(amplitude.max, 50.0, 1e-9);
    EXPECT_NEAR(geneToRealUnits(amplitude, 0.25), 20.0, 1e-9);
    EXPECT_NEAR(geneFromRealUnits(amplitude, 20.0), 0.25, 1e-9);
  }
  EXPECT_EQ(geneFromRealUnits(amplitude, 1e9), 1.0);
  EXPECT_STREQ(geneUnit(GeneKind::Frequency), "rad/s");
  EXPECT_STREQ(geneUnit(GeneKind::Phase), "deg");
}

}  // namespace
}  // namespace gac::editor
