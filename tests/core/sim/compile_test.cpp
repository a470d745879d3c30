#include "core/sim/compile.hpp"

#include "core/model/validation.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/core/sim/sim_test_models.hpp"

namespace gac::sim {
namespace {

using test::box;
using test::hinge;
using ::testing::HasSubstr;

std::string errorsOf(const Project& project) {
  const auto result = compile(project);
  EXPECT_FALSE(result.ok());
  return result.diagnostics().toString();
}

TEST(Compile, TwoBodyHingeBecomesOneMultibodyRootedAtTheHeavierBody) {
  const auto result = compile(test::twoBodyHinge(true, 1.0, 5.0));
  ASSERT_TRUE(result.ok()) << result.diagnostics().toString();
  const Model& model = result.value();
  ASSERT_EQ(model.groups.size(), 1u);
  EXPECT_EQ(model.groups[0].root_body, 1);  // "right" is heavier: nearest the COM
  ASSERT_EQ(model.groups[0].links.size(), 1u);
  EXPECT_EQ(model.hinges[0].link, 0);
  EXPECT_FALSE(model.hinges[0].body1_is_child);  // tree runs right -> left
  EXPECT_EQ(model.genomeLength(), 3u);
  EXPECT_DOUBLE_EQ(model.total_mass, 6.0);
  EXPECT_NEAR(model.initial_com.x, (-1.0 + 5.0) / 6.0, 1e-12);
  EXPECT_EQ(model.steps_per_control, 8);
  EXPECT_TRUE(model.collisionExcluded(0, 1));
}

TEST(Compile, WalkerHasOneTreeWithFixedFeetAndRootTorso) {
  const auto result = compile(test::walker());
  ASSERT_TRUE(result.ok()) << result.diagnostics().toString();
  const Model& model = result.value();
  ASSERT_EQ(model.groups.size(), 1u);
  // The thighs are nearest the centre of mass (y = 1.70); ties go to the first listed.
  EXPECT_EQ(model.bodies[model.groups[0].root_body].name, "left_thigh");
  EXPECT_EQ(model.groups[0].links.size(), 6u);
  for (const ModelLink& link : model.groups[0].links) EXPECT_LT(link.parent_link, static_cast<int>(&link - &model.groups[0].links[0]));
  EXPECT_EQ(model.genomeLength(), 4u * 3u * 2u);
  EXPECT_EQ(model.time_step_starts, (std::vector<double>{0.0, 1.0}));
  EXPECT_TRUE(model.is_foot[*model.findBody("left_foot")]);
  EXPECT_FALSE(model.is_foot[*model.findBody("torso")]);
  // Unjoined bodies that do not touch may collide (legs with each other).
  EXPECT_FALSE(model.collisionExcluded(*model.findBody("left_shin"), *model.findBody("right_shin")));
}

TEST(Compile, LooseBodiesAreTheirOwnGroupsAndStaticBodiesNone) {
  Project project = test::twoBodyHinge();
  project.structure.bodies.push_back(box("ball", {0, 5, 0}, {0.2, 0.2, 0.2}, 0.5));
  Body post = box("post", {3, 1, 0}, {0.1, 1, 0.1}, 0.0);
  post.is_static = true;
  project.structure.bodies.push_back(post);
  const auto result = compile(project);
  ASSERT_TRUE(result.ok()) << result.diagnostics().toString();
  EXPECT_EQ(result->groups.size(), 2u);
  EXPECT_EQ(result->bodies[3].group, -1);
  EXPECT_EQ(result->com_bodies, (std::vector<int>{0, 1}));  // the ball is not part of the character's COM
}

TEST(Compile, HingeJoiningTwoCharactersMakesOneTree) {
  Project project = test::twoBodyHinge();
  project.structure.bodies.push_back(box("a", {-1, 5, 0}, {0.9, 0.2, 0.2}, 1));
  project.structure.bodies.push_back(box("b", {1, 5, 0}, {0.9, 0.2, 0.2}, 1));
  project.structure.hinges.push_back(hinge("ab", "a", "b", {0, 5, 0}, {0, 0, 1}));
  project.structure.hinges.push_back(hinge("bridge", "right", "b", {1, 3.5, 0}, {1, 0, 0}));
  const auto result = compile(project);
  ASSERT_TRUE(result.ok()) << result.diagnostics().toString();
  EXPECT_EQ(result->groups.size(), 1u);
  EXPECT_EQ(result->groups[0].links.size(), 3u);
}

TEST(Compile, ReportsEveryBodyProblemWithItsSource) {
  Project project = test::twoBodyHinge();
  project.structure.bodies[0].source = SourceRef{"Structure.xml", 12, "Body"};
  project.structure.bodies[0].mass = -1;
  project.structure.bodies[1].half_extents = {0, 1, 1};
  const std::string errors = errorsOf(project);
  EXPECT_THAT(errors, HasSubstr("Structure.xml:12: Body: body \"left\": mass must be positive"));
  EXPECT_THAT(errors, HasSubstr("/structure/bodies/1/half_extents: body \"right\": size must be positive"));
}

TEST(Compile, RejectsDuplicateAndMissingNames) {
  Project project = test::twoBodyHinge();
  project.structure.bodies[1].name = "left";
  const std::string errors = errorsOf(project);
  EXPECT_THAT(errors, HasSubstr("duplicate body name \"left\""));
  EXPECT_THAT(errors, HasSubstr("no body named \"right\""));
}

TEST(Compile, RejectsBadHinges) {
  Project project = test::twoBodyHinge();
  auto& h = project.structure.hinges;
  h[0].axis = {0, 0, 0};
  h.push_back(hinge("self", "left", "left", {0, 0, 0}, {1, 0, 0}));
  HingeJoint inverted = hinge("inverted", "left", "right", {0, 2, 0}, {1, 0, 0});
  inverted.limit_low_deg = 30;
  inverted.limit_high_deg = -30;
  inverted.max_force = -5;
  h.push_back(inverted);
  h.push_back(hinge("middle", "left", "right", {0, 2, 0}, {1, 0, 0}));
  const std::string errors = errorsOf(project);
  EXPECT_THAT(errors, HasSubstr("joint \"middle\": axis has zero length"));
  EXPECT_THAT(errors, HasSubstr("joint \"self\" joins body \"left\" to itself"));
  EXPECT_THAT(errors, HasSubstr("joint \"inverted\": low limit 30 is above high limit -30"));
  EXPECT_THAT(errors, HasSubstr("joint \"inverted\": max force must be positive"));
  EXPECT_THAT(errors, HasSubstr("duplicate joint name \"middle\""));
}

TEST(Compile, RejectsLoopsOfJoints) {
  Project project = test::twoBodyHinge();
  project.structure.bodies.push_back(box("top", {0, 4, 0}, {0.2, 0.2, 0.2}, 1));
  project.structure.hinges.push_back(hinge("left_top", "left", "top", {-1, 3, 0}, {0, 0, 1}));
  project.structure.hinges.push_back(hinge("right_top", "right", "top", {1, 3, 0}, {0, 0, 1}));
  EXPECT_THAT(errorsOf(project),
              HasSubstr("joint \"right_top\" closes a loop: \"right\" and \"top\" are already connected"));

  Project doubled = test::twoBodyHinge();
  FixedJoint weld;
  weld.body0 = "left";
  weld.body1 = "right";
  weld.source = SourceRef{"Structure.xml", 40, "Joint"};
  doubled.structure.fixed_joints.push_back(weld);
  EXPECT_THAT(errorsOf(doubled), HasSubstr("Structure.xml:40: Joint: fixed joint 1 closes a loop"));
}

TEST(Compile, RejectsStaticBodiesInsideCharacters) {
  Project project = test::twoBodyHinge();
  project.structure.bodies[0].is_static = true;
  EXPECT_THAT(errorsOf(project), HasSubstr("static body \"left\" cannot be part of a character"));
}

TEST(Compile, RejectsBadTaskAndSettings) {
  Project project = test::twoBodyHinge();
  FixedJoint weld;
  weld.name = "weld";
  weld.body0 = "left";
  weld.body1 = "right";
  project.structure.hinges.clear();
  project.structure.fixed_joints = {weld};
  project.task.controlled_joints = {"weld", "nope"};
  project.task.time_steps = {1.0, 0.0};
  project.task.foot_bodies = {"ghost"};
  project.evolution.ga.gene_ranges.amplitude_deg = {10, 5};
  project.evolution.ga.joint_gene_ranges["nothing"] = SinusoidRanges{};
  project.evolution.ga.genotype_dimension = 7;
  project.scene.physics_step = 0;
  const std::string errors = errorsOf(project);
  EXPECT_THAT(errors, HasSubstr("/task/controlled_joints/0: controlled joint \"weld\" is a fixed joint"));
  EXPECT_THAT(errors, HasSubstr("/task/controlled_joints/1: controlled joint \"nope\" names no revolute joint"));
  EXPECT_THAT(errors, HasSubstr("/task/time_steps/1: time step 2 duration must be positive"));
  EXPECT_THAT(errors, HasSubstr("foot body names a missing body \"ghost\""));
  EXPECT_THAT(errors,
              HasSubstr("/evolution/ga/gene_ranges/amplitude_deg/min: gene ranges: amplitude min 10 is above max 5"));
  EXPECT_THAT(errors, HasSubstr("gene ranges name a missing revolute joint \"nothing\""));
  EXPECT_THAT(errors, HasSubstr("genotype_dimension is 7 but the task needs 12"));
  EXPECT_THAT(errors, HasSubstr("/scene/physics_step: physics step must be in (0, 0.1] seconds"));
}

TEST(Compile, RejectsDuplicateControlledJoints) {
  Project project = test::twoBodyHinge();
  project.task.controlled_joints = {"middle", "middle"};
  EXPECT_THAT(errorsOf(project), HasSubstr("joint \"middle\" is controlled twice"));
}

TEST(Compile, WarnsButCompilesWhenTheStartIsOutsideLimitsOrTimingRounds) {
  Project project = test::twoBodyHinge();
  project.structure.hinges[0].limit_low_deg = 5;
  project.structure.hinges[0].limit_high_deg = 60;
  project.scene.control_interval = 0.03;
  // Validation warns (the loaders print it); the compiled model rounds to whole steps.
  const std::string warnings = validateProject(project).toString();
  EXPECT_THAT(warnings, HasSubstr("outside the limits [5, 60]"));
  EXPECT_THAT(warnings, HasSubstr("using 7 steps"));
  const auto result = compile(project);
  ASSERT_TRUE(result.ok());
  EXPECT_TRUE(result.diagnostics().items().empty()) << result.diagnostics().toString();
  EXPECT_EQ(result->steps_per_control, 7);
}

TEST(Compile, RefusesWhatValidationRefuses) {
  // Rules that once lived only in the compiler, now validation's: compile() refuses them
  // with validation's message.
  Project long_step = test::twoBodyHinge();
  long_step.scene.physics_step = 0.5;
  EXPECT_THAT(errorsOf(long_step), HasSubstr("/scene/physics_step: physics step must be in (0, 0.1] seconds, got 0.5"));
  EXPECT_TRUE(validateProject(long_step).hasErrors());
  Project many_iterations = test::twoBodyHinge();
  many_iterations.scene.solver_iterations = 100000;
  EXPECT_THAT(errorsOf(many_iterations), HasSubstr("solver iterations must be in [1, 1000], got 100000"));
  EXPECT_TRUE(validateProject(many_iterations).hasErrors());
}

TEST(Compile, GeneRangesConvertToRadiansWithPerJointOverrides) {
  Project project = test::walker();
  project.evolution.ga.gene_ranges.amplitude_deg = {0, 90};
  SinusoidRanges knee;
  knee.phase_deg = {-180, 180};
  project.evolution.ga.joint_gene_ranges["left_knee"] = knee;
  const auto result = compile(project);
  ASSERT_TRUE(result.ok()) << result.diagnostics().toString();
  EXPECT_NEAR(result->gene_ranges[0][0].max, 3.14159265358979 / 2, 1e-12);
  EXPECT_NEAR(result->gene_ranges[1][2].min, -3.14159265358979, 1e-12);  // left_knee: controlled joint 1
  EXPECT_NEAR(result->gene_ranges[1][0].max, 45 * 3.14159265358979 / 180, 1e-12);
}

TEST(Compile, StructurePositionOffsetsEveryBodyAndAnchor) {
  Project project = test::twoBodyHinge();
  project.evolution.structure_position = {-450, 0, 0};
  const auto result = compile(project);
  ASSERT_TRUE(result.ok());
  EXPECT_DOUBLE_EQ(result->bodies[0].position.x, -451.0);
  EXPECT_DOUBLE_EQ(result->hinges[0].anchor.x, -450.0);
}

}  // namespace
}  // namespace gac::sim
