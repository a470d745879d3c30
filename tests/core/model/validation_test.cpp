#include "core/model/validation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace gac {
namespace {

/// Two boxes joined by one controlled hinge: valid as it stands.
Project twoBoxes() {
  Project project;
  Body upper;
  upper.name = "Upper";
  upper.position = {0.0, 3.0, 0.0};
  Body lower;
  lower.name = "Lower";
  lower.position = {0.0, 1.0, 0.0};
  project.structure.bodies = {upper, lower};
  HingeJoint knee;
  knee.name = "Knee";
  knee.body0 = "Upper";
  knee.body1 = "Lower";
  knee.anchor = {0.0, 2.0, 0.0};
  project.structure.hinges = {knee};
  project.task.controlled_joints = {"Knee"};
  return project;
}

/// Every message of the project's problems, one per line.
std::string problems(const Project& project) { return validateProject(project).toString(); }

TEST(Validation, ValidProjectHasNoProblems) { EXPECT_EQ(problems(twoBoxes()), ""); }

TEST(Validation, DuplicateBodyAndJointNames) {
  Project project = twoBoxes();
  project.structure.bodies[1].name = "Upper";
  project.structure.hinges[0].body1 = "Upper";
  project.structure.fixed_joints = {FixedJoint{"Knee", "Upper", "Upper", {}}};
  const std::string text = problems(project);
  EXPECT_NE(text.find(":0: /structure/bodies/1/name: duplicate body name \"Upper\"\n"), std::string::npos) << text;
  EXPECT_NE(text.find(":0: /structure/fixed_joints/0/name: duplicate joint name \"Knee\"\n"), std::string::npos) << text;
}

TEST(Validation, JointNamingAMissingBodyOrTheSameBodyTwice) {
  Project project = twoBoxes();
  project.structure.hinges[0].body1 = "Foot";
  project.structure.fixed_joints = {FixedJoint{"", "Upper", "Upper", {}}};
  EXPECT_EQ(problems(project),
            "<input>:0: /structure/hinges/0/body1: joint \"Knee\": no body named \"Foot\"\n"
            "<input>:0: /structure/fixed_joints/0/body1: fixed joint 1 joins body \"Upper\" to itself\n");
}

TEST(Validation, JointsFormingALoop) {
  Project project = twoBoxes();
  project.structure.fixed_joints = {FixedJoint{"Weld", "Lower", "Upper", {}}};
  EXPECT_EQ(problems(project),
            "<input>:0: /structure/fixed_joints/0: fixed joint \"Weld\" closes a loop: \"Lower\" and \"Upper\" are "
            "already connected through other joints\n");
}

TEST(Validation, NonPositiveMassSizeAndRadius) {
  Project project = twoBoxes();
  project.structure.bodies[0].mass = 0.0;
  project.structure.bodies[1].half_extents = {0.5, -1.0, 0.5};
  Body ball;
  ball.name = "Ball";
  ball.shape = BodyShape::Sphere;
  ball.radius = 0.0;
  project.structure.bodies.push_back(ball);
  EXPECT_EQ(problems(project),
            "<input>:0: /structure/bodies/0/mass: body \"Upper\": mass must be positive, got 0\n"
            "<input>:0: /structure/bodies/1/half_extents: body \"Lower\": size must be positive, got (0.5, -1, 0.5)\n"
            "<input>:0: /structure/bodies/2/radius: body \"Ball\": radius must be positive, got 0\n");
}

TEST(Validation, StaticBodiesMayHaveZeroMass) {
  Project project = twoBoxes();
  Body post;
  post.name = "Post";
  post.is_static = true;
  post.mass = 0.0;
  project.structure.bodies.push_back(post);
  EXPECT_EQ(problems(project), "");
}

TEST(Validation, ZeroAxisAndLimitsLowAboveHigh) {
  Project project = twoBoxes();
  project.structure.hinges[0].axis = {0.0, 0.0, 0.0};
  project.structure.hinges[0].limit_low_deg = 30.0;
  project.structure.hinges[0].limit_high_deg = 10.0;
  EXPECT_EQ(problems(project),
            "<input>:0: /structure/hinges/0/axis: joint \"Knee\": axis has zero length\n"
            "<input>:0: /structure/hinges/0/limit_low_deg: joint \"Knee\": low limit 30 is above high limit 10\n");
}

TEST(Validation, NanAndInfinityAnywhereNumeric) {
  Project project = twoBoxes();
  project.structure.bodies[0].position.y = std::numeric_limits<double>::quiet_NaN();
  project.structure.hinges[0].max_force = std::numeric_limits<double>::infinity();
  project.scene.physics_step = std::numeric_limits<double>::quiet_NaN();
  project.evolution.ga.selection_rate = -std::numeric_limits<double>::infinity();
  EXPECT_EQ(problems(project),
            "<input>:0: /structure/bodies/0/position: body \"Upper\": position must be finite numbers, got (0, nan, 0)\n"
            "<input>:0: /structure/hinges/0/max_force: joint \"Knee\": max force must be a finite number, got inf\n"
            "<input>:0: /evolution/ga/selection_rate: selection_rate must be a finite number, got -inf\n"
            "<input>:0: /scene/physics_step: physics step must be a finite number, got nan\n");
}

TEST(Validation, ControlledJointAndGoalsNamingSomethingMissing) {
  Project project = twoBoxes();
  project.structure.fixed_joints = {FixedJoint{"Weld", "Lower", "Foot", {}}};
  project.task.controlled_joints = {"Knee", "Hip", "Weld", "Knee"};
  PositionGoal goal;
  goal.body = "Head";
  project.task.body_position_goals = {goal};
  VelocityGoal velocity;
  velocity.body = "Tail";
  project.task.body_velocity_goals = {velocity};
  project.task.energy_weights = {{"Wing", 1.0}};
  project.task.foot_bodies = {"Lower", "Claw", "Lower"};
  const std::string text = problems(project);
  EXPECT_NE(text.find("/task/controlled_joints/1: controlled joint \"Hip\" names no revolute joint of the structure\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("/task/controlled_joints/2: controlled joint \"Weld\" is a fixed joint, not a revolute joint\n"),
            std::string::npos);
  EXPECT_NE(text.find("/task/controlled_joints/3: joint \"Knee\" is controlled twice\n"), std::string::npos);
  EXPECT_NE(text.find("/task/body_position_goals/0/body: position goal names a missing body \"Head\"\n"), std::string::npos);
  EXPECT_NE(text.find("/task/body_velocity_goals/0/body: velocity goal names a missing body \"Tail\"\n"), std::string::npos);
  EXPECT_NE(text.find("/task/energy_weights/Wing: energy weight names a missing body \"Wing\"\n"), std::string::npos);
  EXPECT_NE(text.find("/task/foot_bodies/1: foot body names a missing body \"Claw\"\n"), std::string::npos);
  EXPECT_NE(text.find("/task/foot_bodies/2: body \"Lower\" is listed as a foot twice\n"), std::string::npos);
}

TEST(Validation, NonPositiveStepDuration) {
  Project project = twoBoxes();
  project.task.time_steps = {5.0, 0.0, -1.0};
  EXPECT_EQ(problems(project),
            "<input>:0: /task/time_steps/1: time step 2 duration must be positive, got 0\n"
            "<input>:0: /task/time_steps/2: time step 3 duration must be positive, got -1\n");
  project.task.time_steps.clear();
  EXPECT_EQ(problems(project), "<input>:0: /task/time_steps: there must be at least one time step\n");
}

TEST(Validation, ProbabilitiesOutsideZeroOne) {
  Project project = twoBoxes();
  project.evolution.ga.mutation_probability = 1.5;
  project.evolution.ga.discard_rate = -0.1;
  EXPECT_EQ(problems(project),
            "<input>:0: /evolution/ga/discard_rate: discard_rate must be a probability in [0, 1], got -0.1\n"
            "<input>:0: /evolution/ga/mutation_probability: mutation_probability must be a probability in [0, 1], got 1.5\n");
}

TEST(Validation, MinAboveMax) {
  Project project = twoBoxes();
  project.evolution.ga.min_mutation_probability = 0.5;
  project.evolution.ga.max_mutation_probability = 0.2;
  project.evolution.ga.gene_ranges.frequency_rad_per_s = {3.0, 1.0};
  EXPECT_EQ(problems(project),
            "<input>:0: /evolution/ga/min_mutation_probability: min_mutation_probability 0.5 is above "
            "max_mutation_probability 0.2\n"
            "<input>:0: /evolution/ga/gene_ranges/frequency_rad_per_s/min: gene ranges: frequency min 3 is above max 1\n");
}

TEST(Validation, PopulationBelowTwo) {
  Project project = twoBoxes();
  project.evolution.ga.number_of_individuals = 1;
  EXPECT_EQ(problems(project),
            "<input>:0: /evolution/ga/number_of_individuals: population size (number_of_individuals) must be at least "
            "2, got 1\n");
}

TEST(Validation, GenotypeDimensionMustMatchTheTask) {
  Project project = twoBoxes();
  project.task.time_steps = {2.0, 3.0};
  project.evolution.ga.genotype_dimension = 6;
  EXPECT_EQ(problems(project), "");
  project.evolution.ga.genotype_dimension = 3;
  EXPECT_EQ(problems(project),
            "<input>:0: /evolution/ga/genotype_dimension: genotype_dimension is 3 but the task needs 6 (1 controlled "
            "joints x 3 x 2 time steps)\n");
}

TEST(Validation, KeyPoseTimeAndNegativeTolerance) {
  Project project = twoBoxes();
  KeyPose early;
  early.time = 0.0;
  early.targets = {KeyPoseTarget{"Upper", true, {}, {}, {0.1, -0.2, 0.1}}};
  KeyPose late;
  late.time = 6.0;
  late.targets = {KeyPoseTarget{"Ghost", true, {}, {}, {}}};
  project.task.key_poses = {early, late};
  project.task.com_position_controlled = true;
  project.task.com_position_goal.tolerance = {-1.0, 0.0, 0.0};
  EXPECT_EQ(problems(project),
            "<input>:0: /task/com_position_goal/tolerance: COM position goal: tolerance must not be negative, got (-1, 0, 0)\n"
            "<input>:0: /task/key_poses/0/time: key-pose 1: time 0 s is outside (0, 5] s, the animation's duration\n"
            "<input>:0: /task/key_poses/0/targets/0/tolerance: key-pose 1 target \"Upper\": tolerance must not be "
            "negative, got (0.1, -0.2, 0.1)\n"
            "<input>:0: /task/key_poses/1/time: key-pose 2: time 6 s is outside (0, 5] s, the animation's duration\n"
            "<input>:0: /task/key_poses/1/targets/0/body: key-pose 2 names a missing body \"Ghost\"\n");
}

TEST(Validation, ScenePhysicsValues) {
  Project project = twoBoxes();
  project.scene.physics_step = 0.0;
  project.scene.solver_iterations = 0;
  project.scene.ground_restitution = 2.0;
  EXPECT_EQ(problems(project),
            "<input>:0: /scene/ground_restitution: ground restitution must lie in [0, 1], got 2\n"
            "<input>:0: /scene/physics_step: physics step must be in (0, 0.1] seconds, got 0\n"
            "<input>:0: /scene/solver_iterations: solver iterations must be in [1, 1000], got 0\n");
  project = twoBoxes();
  project.scene.physics_step = 0.5;
  project.scene.control_interval = 0.5;
  project.scene.solver_iterations = 100000;
  EXPECT_EQ(problems(project),
            "<input>:0: /scene/physics_step: physics step must be in (0, 0.1] seconds, got 0.5\n"
            "<input>:0: /scene/solver_iterations: solver iterations must be in [1, 1000], got 100000\n");
}

TEST(Validation, RobustStepsArePhysicsStepsAndAtMostFour) {
  Project project = twoBoxes();
  project.scene.robust_steps = {0.005, 0.0, std::numeric_limits<double>::infinity()};
  EXPECT_EQ(problems(project),
            "<input>:0: /scene/robust_steps/1: robust step must be in (0, 0.1] seconds, got 0\n"
            "<input>:0: /scene/robust_steps/2: robust step must be a finite number, got inf\n");
  project.scene.robust_steps = {0.005, 0.006, 0.007, 0.008, 0.009};
  EXPECT_EQ(problems(project),
            "<input>:0: /scene/robust_steps: at most 4 robust steps (each one more simulation per genome), got 5\n");
  project.scene.robust_steps = {0.005, 0.006, 0.007, 0.008};
  EXPECT_EQ(problems(project), "");
}

TEST(Validation, ControlIntervalsAreWholePhysicsSteps) {
  Project project = twoBoxes();
  project.scene.physics_step = 0.01;
  project.scene.control_interval = 0.025;
  EXPECT_EQ(problems(project),
            "<input>:0: /scene/control_interval: warning: control interval 0.025 s is not a whole number of physics "
            "steps; using 3 steps (0.03 s)\n");
  EXPECT_EQ(controlSteps(project.scene), 3);
}

TEST(Validation, StaticBodiesCannotBeJoined) {
  Project project = twoBoxes();
  project.structure.bodies[1].is_static = true;
  EXPECT_EQ(problems(project),
            "<input>:0: /structure/hinges/0/body1: joint \"Knee\": static body \"Lower\" cannot be part of a "
            "character (make it dynamic or remove the joint)\n");
}

TEST(Validation, GaitControllerSettings) {
  Project project = twoBoxes();
  ControllerSettings& controller = project.task.controller;
  controller.kind = ControllerKind::Gait;
  controller.tracking_gain = -1.0;
  controller.ramp_seconds = -0.5;
  controller.mirrored = {{"Knee", "Knee"}, {"Knee", "Ghost"}};
  controller.balance.body = "Ghost";
  controller.balance.max_gain = 0.0;
  EXPECT_EQ(problems(project),
            "<input>:0: /task/controller/tracking_gain: tracking gain must not be negative, got -1\n"
            "<input>:0: /task/controller/ramp_seconds: ramp time must not be negative, got -0.5\n"
            "<input>:0: /task/controller/mirrored/0/right: a joint cannot mirror itself (\"Knee\")\n"
            "<input>:0: /task/controller/mirrored/1/right: mirrored joint \"Ghost\" names no revolute joint of the "
            "structure\n"
            "<input>:0: /task/controller/balance/body: balance body \"Ghost\" is not a moving body\n"
            "<input>:0: /task/controller/balance/max_gain: the largest balance gain must be positive, got 0\n");
  // The thesis controller has no such settings: the same values are not looked at.
  controller.kind = ControllerKind::Thesis;
  EXPECT_EQ(problems(project), "");
}

TEST(Validation, UprightRequirementsAndStandardisingValues) {
  Project project = twoBoxes();
  project.task.upright = {UprightRequirement{"Upper", 0.0, -1.0, {}}};
  project.task.standard_distance = 0.0;
  EXPECT_EQ(problems(project),
            "<input>:0: /task/standard_distance: standardizing distance must be positive, got 0\n"
            "<input>:0: /task/upright/0/max_tilt_deg: upright requirement's max tilt must be in (0, 180] degrees\n"
            "<input>:0: /task/upright/0/min_height: upright requirement's min height must not be negative, got -1\n");
}

TEST(Validation, KeyPoseAtTheEndWithinRoundingIsInside) {
  Project project = twoBoxes();
  project.task.time_steps = {0.7, 0.1};  // 0.7999999999999999 s
  KeyPose pose;
  pose.time = 0.8;
  pose.targets.push_back(KeyPoseTarget{});
  project.task.key_poses = {pose};
  EXPECT_EQ(problems(project), "");
}

TEST(Validation, UsesTheSourceIndexAndElementSources) {
  Project project = twoBoxes();
  project.structure.bodies[0].mass = -1.0;
  project.structure.bodies[1].mass = -2.0;
  project.structure.bodies[1].source = {"Structure.xml", 20, "Body"};
  SourceIndex sources;
  sources["/structure/bodies/0/mass"] = {"Structure.xml", 9, "Mass"};
  EXPECT_EQ(validateProject(project, sources).toString(),
            "Structure.xml:9: Mass: body \"Upper\": mass must be positive, got -1\n"
            "Structure.xml:20: Body: body \"Lower\": mass must be positive, got -2\n");
}

TEST(Validation, WarnsWhenNothingIsControlled) {
  Project project = twoBoxes();
  project.task.controlled_joints.clear();
  const Diagnostics diagnostics = validateProject(project);
  EXPECT_FALSE(diagnostics.hasErrors());
  EXPECT_EQ(diagnostics.toString(),
            "<input>:0: /task/controlled_joints: warning: no joint is controlled, so there is nothing to evolve\n");
}

}  // namespace
}  // namespace gac
