#pragma once
// A project with every field set away from its default, for round-trip tests.

#include "core/model/project.hpp"

namespace gac::testing {

/// Two boxes and a sphere, one hinge, one fixed joint, a static post, and every task,
/// evolution, scene and view field changed from its default.
inline Project richProject() {
  Project project;
  project.name = "Rich \"test\" project";

  Body torso;
  torso.name = "Torso";
  torso.material = "skin";
  torso.colour = {0.25f, 0.5f, 0.9f};
  torso.shape = BodyShape::Box;
  torso.position = {0.5, 3.25, -1.0};
  torso.orientation = {30.0, {0.0, 0.0, 1.0}};
  torso.com_offset = {0.0, 0.1, 0.0};
  torso.mass = 7.5;
  torso.half_extents = {0.6, 0.4, 0.3};
  Body leg = torso;
  leg.name = "Leg";
  leg.material = "cube";
  leg.position = {0.5, 1.5, -1.0};
  leg.orientation = {0.0, {0.0, 1.0, 0.0}};
  leg.mass = 2.0;
  leg.half_extents = {0.2, 1.0, 0.2};
  Body head;
  head.name = "Head";
  head.material = "sphere";
  head.shape = BodyShape::Sphere;
  head.position = {0.5, 4.0, -1.0};
  head.mass = 0.75;
  head.radius = 0.35;
  Body post;
  post.name = "Post";
  post.position = {3.0, 1.0, 8.0};
  post.half_extents = {0.1, 1.0, 0.1};
  post.mass = 1.0;
  post.is_static = true;
  post.colour = {1.0f, 1.0f, 0.0f};
  project.structure.bodies = {torso, leg, head, post};

  HingeJoint hip;
  hip.name = "Hip";
  hip.body0 = "Torso";
  hip.body1 = "Leg";
  hip.anchor = {0.5, 2.5, -1.0};
  hip.axis = {-1.0, 0.0, 0.0};
  hip.limit_low_deg = -45.5;
  hip.limit_high_deg = 60.0;
  hip.max_force = 250.0;
  project.structure.hinges = {hip};
  project.structure.fixed_joints = {FixedJoint{"Neck", "Torso", "Head", {}}};

  Task& task = project.task;
  task.time_steps = {2.5, 1.25};
  task.standard_distance = 12.0;
  task.standard_velocity = 8.0;
  task.standard_energy = 5000.0;
  task.controlled_joints = {"Hip"};
  task.com_position_controlled = true;
  task.com_position_goal.absolute = true;
  task.com_position_goal.target = {0.0, 2.0, 10.0};
  task.com_position_goal.use = {true, false, true};
  task.com_position_goal.max_distance = {1.0, 2.0, 3.0};
  task.com_position_goal.control_only_at_end = {true, false, false};
  task.com_position_goal.accurate = {false, true, true};
  task.com_position_goal.tolerance = {0.1, 0.2, 0.3};
  PositionGoal head_goal;
  head_goal.body = "Head";
  head_goal.target = {0.0, 0.0, 10.0};
  head_goal.use = {false, true, true};
  head_goal.max_distance = {0.0, 2.0, 0.0};
  head_goal.control_only_at_end = {false, true, false};
  head_goal.accurate = {true, false, true};
  head_goal.tolerance = {0.5, 0.0, 0.5};
  task.body_position_goals = {head_goal};
  task.com_velocity_controlled = true;
  task.com_velocity_goal.velocity = {0.0, 0.0, 1.5};
  task.com_velocity_goal.max_difference = {0.5, 0.5, 0.5};
  VelocityGoal leg_velocity;
  leg_velocity.body = "Leg";
  leg_velocity.velocity = {0.1, 0.2, 0.3};
  leg_velocity.max_difference = {1.0, 0.0, 1.0};
  task.body_velocity_goals = {leg_velocity};
  task.energy_minimised = true;
  task.energy_weights = {{"Leg", 0.5}, {"Torso", 2.0}};
  task.foot_bodies = {"Leg"};
  KeyPose middle;
  middle.time = 1.5;
  middle.targets = {KeyPoseTarget{"Head", false, {0.0, 0.5, 2.0}, {true, false, true}, {0.2, 0.2, 0.2}},
                    KeyPoseTarget{"", true, {0.5, 2.0, 3.0}, {true, true, false}, {0.0, 0.1, 0.0}}};
  KeyPose late;
  late.time = 3.0;
  late.targets = {KeyPoseTarget{"Leg", true, {0.5, 1.5, 5.0}, {true, true, true}, {1.0, 1.0, 1.0}}};
  task.key_poses = {middle, late};
  task.penalty_mode = PenaltyMode::Abort;
  task.penalty_check_interval = 0.25;
  task.penalty_per_violation = 3.0;
  task.upright = {UprightRequirement{"Torso", 25.0, 1.5, {}}, UprightRequirement{"Head", 40.0, 0.0, {}}};
  task.only_feet_touch_ground = true;
  task.end_when_fallen = true;
  task.fall_penalty_per_violation = 0.02;

  EvolutionSettings& evolution = project.evolution;
  evolution.show_rendering = true;
  evolution.structure_debug = true;
  evolution.load_environment = true;
  evolution.load_environment_file = "start.cdb";
  evolution.save_environment_at_last_frame = false;
  evolution.save_environment_file = "end.cdb";
  evolution.camera = {{-10.0, 5.0, 2.5}, 1.0, -15.0, 90.0};
  evolution.structure_position = {-450.0, 0.0, 0.125};
  evolution.scene_model_name = "stadium.mesh";
  GaSettings& ga = evolution.ga;
  ga.genotype_dimension = 6;
  ga.number_of_individuals = 64;
  ga.number_of_generations = 20;
  ga.selection_rate = 0.2;
  ga.discard_rate = 0.15;
  ga.mutation_probability = 0.25;
  ga.min_mutation_probability = 0.05;
  ga.max_mutation_probability = 0.5;
  ga.mutation_probability_normalizer = 3.0;
  ga.mutation_mode = MutationMode::Static;
  ga.good_solution_value = 0.01;
  ga.load_generation = true;
  ga.generation_file = "previous.dna";
  ga.seed = 18446744073709551557ull;
  ga.threads = 3;
  ga.first_generation_factor = 3.0;
  ga.selection = SelectionMethod::Roulette;
  ga.crossover = CrossoverMethod::FitnessProportioned;
  ga.mutation_range = 0.2;
  ga.elite_similarity_threshold = 0.02;
  ga.gene_ranges = {{5.0, 40.0}, {0.5, 6.0}, {-90.0, 90.0}};
  ga.joint_gene_ranges = {{"Hip", {{0.0, 20.0}, {1.0, 2.0}, {0.0, 180.0}}}};
  ga.optimiser = OptimiserKind::Cmaes;
  ga.cmaes = {12, 0.125, false, 4};

  Scene& scene = project.scene;
  scene.gravity = {0.0, -9.0, 0.5};
  scene.has_ground = false;
  scene.ground_static_friction = 0.8;
  scene.ground_dynamic_friction = 0.6;
  scene.ground_restitution = 0.1;
  scene.physics_step = 1.0 / 120.0;
  scene.control_interval = 1.0 / 20.0;
  scene.solver_iterations = 25;
  scene.robust_steps = {1.0 / 100.0, 1.0 / 150.0};
  scene.playback_rate = 30.0;
  scene.blow_up_speed = 150.0;
  scene.uncontrolled_joints = UncontrolledJointMode::Passive;

  project.view = {{1.0, 2.0, 3.0}, 12.5, -30.0, 45.0};
  return project;
}

}  // namespace gac::testing
