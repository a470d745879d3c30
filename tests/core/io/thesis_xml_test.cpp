#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "core/io/atomic_write.hpp"
#include "core/io/project_files.hpp"
#include "core/model/enum_names.hpp"
#include "tests/core/io/rich_project.hpp"
#include "tests/temp_folder.hpp"

namespace gac::io {
namespace {

namespace fs = std::filesystem;

const fs::path kAppendix = fs::path(GAC_THESIS_DIR) / "thesis-appendix";

using test::TempFolder;

/// Loads a folder holding only the given Structure.xml text (and optionally the others).
Result<Project> loadStructure(const TempFolder& folder, const std::string& structure, const std::string& phenotype = "",
                              const std::string& inputs = "") {
  folder.write("Structure.xml", structure);
  if (!phenotype.empty()) folder.write("Phenotype.xml", phenotype);
  if (!inputs.empty()) folder.write("Application_inputs.xml", inputs);
  return loadThesisFolder(folder.path());
}

/// The diagnostics (errors only, unless `with_warnings`), folder prefix removed from file names.
std::string messages(const Result<Project>& result, const TempFolder& folder, bool with_warnings = false) {
  std::string text;
  for (const Diagnostic& item : result.diagnostics().items())
    if (with_warnings || item.severity == Severity::Error) text += item.toString() + "\n";
  const std::string prefix = folder.path().string() + "/";
  for (auto at = text.find(prefix); at != std::string::npos; at = text.find(prefix)) text.erase(at, prefix.size());
  return text;
}

const char* kTwoBodies = R"(<?xml version="1.0" ?>
<Structure>
<Bodies number_of_bodies = "2" >
<Body>
<Name value = "A" />
<Type value = "box" />
<Position x = "0.0" y = "1.0" z = "0.0" />
<Mass value = "1.0" />
<Dimension x = "0.5" y = "0.5" z = "0.5" />
</Body>
<Body>
<Name value = "B" />
<Type value = "sphere" />
<Position x = "0.0" y = "3.0" z = "0.0" />
<Mass value = "1.0" />
<Dimension radius = "0.5" />
</Body>
</Bodies>
<Revolute_Joints number_of_revolute_joints = "1" >
<Joint>
<Name value = "J" />
<Actors actor0 = "A" actor1 = "B" />
<Anchor x = "0.0" y = "2.0" z = "0.0" />
<Axis x = "1.0" y = "0.0" z = "0.0" />
</Joint>
</Revolute_Joints>
</Structure>
)";

// --- the thesis' own example -----------------------------------------------------------------

TEST(ThesisXml, AppendixExamplesLoadUnchanged) {
  auto loaded = loadThesisFolder(kAppendix);
  ASSERT_TRUE(loaded.ok()) << loaded.diagnostics().toString();
  // The example's knee starts outside its limits: the one warning (the simulation pushes it in).
  EXPECT_EQ(loaded.diagnostics().toString(),
            kAppendix.string() +
                "/Structure.xml:51: Limits: warning: joint \"Leg_1_pitch\": the initial pose (angle 0) is "
                "outside the limits [5, 60] degrees; the limit pushes the joint in at the start\n");
  const Project& project = loaded.value();
  ASSERT_EQ(project.structure.bodies.size(), 3u);
  const Body& sphere = project.structure.bodies[0];
  EXPECT_EQ(sphere.name, "Leg_1_sphere");
  EXPECT_EQ(sphere.material, "sphere");
  EXPECT_EQ(sphere.shape, BodyShape::Sphere);
  EXPECT_EQ(sphere.position, (Vec3{-1.4, 4.4, 1.6}));
  EXPECT_EQ(sphere.mass, 0.5);
  EXPECT_EQ(sphere.radius, 0.4);
  EXPECT_EQ(sphere.source.line, 6);
  const Body& lower = project.structure.bodies[2];
  EXPECT_EQ(lower.name, "Leg_1_inf");
  EXPECT_EQ(lower.half_extents, (Vec3{0.39, 1.0, 0.4}));
  ASSERT_EQ(project.structure.hinges.size(), 1u);
  const HingeJoint& pitch = project.structure.hinges[0];
  EXPECT_EQ(pitch.name, "Leg_1_pitch");
  EXPECT_EQ(pitch.body0, "Leg_1_sup");
  EXPECT_EQ(pitch.body1, "Leg_1_inf");
  EXPECT_EQ(pitch.anchor, (Vec3{-1.4, 2.0, 2.0}));
  EXPECT_EQ(pitch.axis, (Vec3{-1.0, 0.0, 0.0}));
  EXPECT_EQ(pitch.limit_low_deg, 5.0);
  EXPECT_EQ(pitch.limit_high_deg, 60.0);
  EXPECT_EQ(pitch.max_force, 100.0);
  ASSERT_EQ(project.structure.fixed_joints.size(), 1u);
  EXPECT_EQ(project.structure.fixed_joints[0].body1, "Leg_1_sphere");

  const Task& task = project.task;
  EXPECT_EQ(task.time_steps, std::vector<double>{5.0});
  EXPECT_EQ(task.standard_energy, 100000.0);
  EXPECT_EQ(task.controlled_joints, std::vector<std::string>{"Leg_1_pitch"});
  EXPECT_FALSE(task.com_position_controlled);
  ASSERT_EQ(task.body_position_goals.size(), 1u);
  EXPECT_EQ(task.body_position_goals[0].body, "Leg_1_sphere");
  EXPECT_FALSE(task.body_position_goals[0].absolute);
  EXPECT_EQ(task.body_position_goals[0].target, (Vec3{0.0, 0.0, 10.0}));
  EXPECT_EQ(task.body_position_goals[0].max_distance, (Vec3{0.0, 2.0, 0.0}));
  EXPECT_EQ(task.body_position_goals[0].accurate, (AxisFlags{true, true, true}));
  EXPECT_EQ(task.body_position_goals[0].control_only_at_end, (AxisFlags{false, false, false}));
  ASSERT_EQ(task.body_velocity_goals.size(), 1u);
  EXPECT_EQ(task.body_velocity_goals[0].body, "Leg_1_sphere");
  EXPECT_FALSE(task.energy_minimised);

  const EvolutionSettings& evolution = project.evolution;
  EXPECT_TRUE(evolution.save_environment_at_last_frame);
  EXPECT_EQ(evolution.camera.position, (Vec3{-435.0, 8.0, 25.0}));
  EXPECT_EQ(evolution.camera.yaw_deg, 45.0);
  EXPECT_EQ(evolution.structure_position, (Vec3{-450.0, 0.0, 0.0}));
  EXPECT_EQ(evolution.scene_model_name, "stadium.mesh");
  EXPECT_EQ(evolution.ga.genotype_dimension, 3);
  EXPECT_EQ(evolution.ga.number_of_individuals, 100);
  EXPECT_EQ(evolution.ga.mutation_mode, MutationMode::Dynamic);
  EXPECT_EQ(evolution.ga.good_solution_value, 0.05);
  EXPECT_FALSE(evolution.ga.load_generation);
}

TEST(ThesisXml, AppendixExampleWrittenBackKeepsEveryThesisElement) {
  auto loaded = loadThesisFolder(kAppendix);
  ASSERT_TRUE(loaded.ok());
  const auto files = thesisXmlFiles(loaded.value());
  ASSERT_EQ(files.size(), 3u);
  EXPECT_EQ(files[0].first, "Structure.xml");
  const std::string& structure = files[0].second;
  EXPECT_NE(structure.find("<Bodies number_of_bodies=\"3\">"), std::string::npos) << structure;
  EXPECT_NE(structure.find("<Orientation angle=\"0.0\" x=\"0.0\" y=\"1.0\" z=\"0.0\"/>"), std::string::npos);
  EXPECT_NE(structure.find("<Dimension radius=\"0.4\"/>"), std::string::npos);
  EXPECT_NE(structure.find("<Limits low=\"5.0\" high=\"60.0\"/>"), std::string::npos);
  EXPECT_EQ(structure.find("Colour"), std::string::npos);  // no extension where the value is default
  const std::string& phenotype = files[1].second;
  EXPECT_NE(phenotype.find("<Time_steps number=\"1\">"), std::string::npos) << phenotype;
  EXPECT_NE(phenotype.find("<Goal is_the_desired_position=\"false\" x=\"0.0\" y=\"0.0\" z=\"10.0\" use_x=\"true\" "
                           "use_y=\"true\" use_z=\"true\"/>"),
            std::string::npos);
  const std::string& inputs = files[2].second;
  EXPECT_NE(inputs.find("use_dynamic_mutation_probability=\"true\" a_good_solution_value=\"0.05\" "
                        "load_generation=\"false\"/>"),
            std::string::npos)
      << inputs;
}

// --- round trips --------------------------------------------------------------------------------

TEST(ThesisXml, RichProjectRoundTripsThroughXml) {
  TempFolder folder("rich");
  const Project original = testing::richProject();
  ASSERT_FALSE(saveThesisFolder(original, folder.path()).hasErrors());
  auto loaded = loadThesisFolder(folder.path());
  ASSERT_TRUE(loaded.ok()) << loaded.diagnostics().toString();
  EXPECT_EQ(loaded.diagnostics().toString(), "");
  EXPECT_TRUE(loaded.value() == original) << projectToJson(loaded.value());
  EXPECT_EQ(projectToJson(loaded.value()), projectToJson(original));
}

// The gait controller (a GAC extension: <Controller> in Phenotype.xml) survives JSON and XML.
TEST(ThesisXml, GaitControllerRoundTripsThroughJsonAndXml) {
  TempFolder folder("gait");
  Project original = testing::richProject();
  Body second_leg = original.structure.bodies[1];
  second_leg.name = "Leg2";
  second_leg.position.x = -0.5;
  original.structure.bodies.push_back(second_leg);
  original.structure.hinges.push_back(original.structure.hinges.front());
  original.structure.hinges.back().name = "Hip2";
  original.structure.hinges.back().body1 = "Leg2";
  original.structure.hinges.back().anchor.x = -0.5;
  original.task.controlled_joints.push_back("Hip2");
  ControllerSettings& controller = original.task.controller;
  controller.kind = ControllerKind::Gait;
  controller.tracking_gain = 7.5;
  controller.ramp_seconds = 0.25;
  controller.mirrored = {MirroredJoints{"Hip", "Hip2"}};
  controller.balance.body = "Torso";
  controller.balance.signals = {BalanceSignal::Roll, BalanceSignal::SpeedError, BalanceSignal::ComOffset};
  controller.balance.max_gain = 1.5;
  controller.balance.forward_speed = 2.0;
  controller.balance.by_leg = true;
  original.evolution.ga.genotype_dimension = 0;
  auto from_json = parseProjectJson(projectToJson(original), "gait.gac.json");
  ASSERT_TRUE(from_json.ok()) << from_json.diagnostics().toString();
  EXPECT_TRUE(from_json.value() == original) << projectToJson(from_json.value());
  ASSERT_FALSE(saveThesisFolder(original, folder.path()).hasErrors());
  auto from_xml = loadThesisFolder(folder.path());
  ASSERT_TRUE(from_xml.ok()) << from_xml.diagnostics().toString();
  // The test's mirrored joint keeps ranges of its own, which the gait controller ignores.
  EXPECT_NE(from_xml.diagnostics().toString().find(
                "warning: mirrored joint \"Hip2\" has gene ranges of its own; it uses those of \"Hip\""),
            std::string::npos)
      << from_xml.diagnostics().toString();
  EXPECT_EQ(from_xml.diagnostics().errorCount(), 0u);
  EXPECT_EQ(projectToJson(from_xml.value()), projectToJson(original));
  auto phenotype = readTextFile(folder.path() / "Phenotype.xml");
  ASSERT_TRUE(phenotype.ok());
  EXPECT_NE(phenotype.value().find("<Controller kind=\"gait\""), std::string::npos);
  EXPECT_NE(phenotype.value().find("signals=\"roll speed_error com_offset\""), std::string::npos);
  EXPECT_NE(phenotype.value().find("by_leg=\"true\""), std::string::npos);
  EXPECT_NE(phenotype.value().find("<Fall_check only_feet_touch_ground=\"true\" end_when_fallen=\"true\" penalty_per_violation=\"0.02\">"),
            std::string::npos);
}

TEST(ThesisXml, AnUnknownBalanceSignalNamesFileAndLine) {
  TempFolder folder("signal");
  ASSERT_FALSE(saveThesisFolder(testing::richProject(), folder.path()).hasErrors());
  auto phenotype = readTextFile(folder.path() / "Phenotype.xml");
  ASSERT_TRUE(phenotype.ok());
  std::string text = phenotype.value();
  const std::size_t end = text.find("</Phenotype>");
  text.insert(end, "  <Controller kind=\"gait\">\n    <Balance body=\"Torso\" signals=\"pitch wobble\"/>\n  </Controller>\n");
  folder.write("Phenotype.xml", text);
  auto loaded = loadThesisFolder(folder.path());
  ASSERT_FALSE(loaded.ok());
  EXPECT_NE(loaded.diagnostics().toString().find("Phenotype.xml:"), std::string::npos);
  EXPECT_NE(loaded.diagnostics().toString().find("unknown balance signal \"wobble\""), std::string::npos)
      << loaded.diagnostics().toString();
}

TEST(ThesisXml, JsonToXmlToJsonToXmlGivesIdenticalBytes) {
  TempFolder folder("bytes");
  const std::string json = projectToJson(testing::richProject());
  auto from_json = parseProjectJson(json, "rich.gac.json");
  ASSERT_TRUE(from_json.ok());
  ASSERT_FALSE(saveThesisFolder(from_json.value(), folder.path() / "first").hasErrors());
  auto from_xml = loadThesisFolder(folder.path() / "first");
  ASSERT_TRUE(from_xml.ok()) << from_xml.diagnostics().toString();
  const std::string json_again = projectToJson(from_xml.value());
  EXPECT_EQ(json_again, json);
  auto from_json_again = parseProjectJson(json_again, "again.gac.json");
  ASSERT_TRUE(from_json_again.ok());
  ASSERT_FALSE(saveThesisFolder(from_json_again.value(), folder.path() / "second").hasErrors());
  for (const char* name : {"Structure.xml", "Phenotype.xml", "Application_inputs.xml"}) {
    auto first = readTextFile(folder.path() / "first" / name);
    auto second = readTextFile(folder.path() / "second" / name);
    ASSERT_TRUE(first.ok() && second.ok());
    EXPECT_EQ(first.value(), second.value()) << name;
  }
}

TEST(ThesisXml, LoadProjectAcceptsAThesisFolderAndItsStructureFile) {
  auto folder = loadProject(kAppendix);
  ASSERT_TRUE(folder.ok()) << folder.diagnostics().toString();
  auto file = loadProject(kAppendix / "Structure.xml");
  ASSERT_TRUE(file.ok()) << file.diagnostics().toString();
  EXPECT_TRUE(folder.value() == file.value());
}

TEST(ThesisXml, OnlyStructureIsRequired) {
  TempFolder folder("only-structure");
  auto loaded = loadStructure(folder, kTwoBodies);
  ASSERT_TRUE(loaded.ok()) << loaded.diagnostics().toString();
  EXPECT_TRUE(loaded->task == Task{});
  EXPECT_TRUE(loaded->evolution == EvolutionSettings{});
  EXPECT_EQ(loaded->structure.bodies.size(), 2u);
  TempFolder empty("no-structure");
  auto missing = loadThesisFolder(empty.path());
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(messages(missing, empty), "Structure.xml:0: no such file (a thesis folder needs Structure.xml)\n");
}

// --- errors, each with its message ---------------------------------------------------------------

TEST(ThesisXmlErrors, EmptyFile) {
  TempFolder folder("empty");
  auto loaded = loadStructure(folder, "\n\n");
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(messages(loaded, folder), "Structure.xml:1: the file is empty; expected <Structure>\n");
}

TEST(ThesisXmlErrors, MalformedXml) {
  TempFolder folder("malformed");
  auto loaded = loadStructure(folder, "<?xml version=\"1.0\" ?>\n<Structure>\n<Bodies number_of_bodies = \"0\">\n</Structure>\n");
  ASSERT_FALSE(loaded.ok());
  const std::string text = messages(loaded, folder);
  EXPECT_EQ(text.rfind("Structure.xml:3: malformed XML: XML_ERROR_MISMATCHED_ELEMENT", 0), 0u) << text;
}

TEST(ThesisXmlErrors, UnknownRootElement) {
  TempFolder folder("root");
  auto loaded = loadStructure(folder, "<?xml version=\"1.0\" ?>\n\n<Skeleton>\n</Skeleton>\n");
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(messages(loaded, folder), "Structure.xml:3: Skeleton: unknown root element <Skeleton> (expected <Structure>)\n");
}

TEST(ThesisXmlErrors, CountsThatDisagreeWithTheChildren) {
  TempFolder folder("counts");
  std::string structure = kTwoBodies;
  structure.replace(structure.find("number_of_bodies = \"2\""), 22, "number_of_bodies = \"1000000000\"");
  structure.replace(structure.find("number_of_revolute_joints = \"1\""), 31, "number_of_revolute_joints = \"x\"");
  const char* phenotype = R"(<Phenotype>
<Valuation_parameters>
<Time_steps number = "2">
<Step value = "5.0" />
</Time_steps>
<Joints_controlled number = "0">
<Joint name = "J" />
</Joints_controlled>
</Valuation_parameters>
</Phenotype>
)";
  auto loaded = loadStructure(folder, structure, phenotype);
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(messages(loaded, folder),
            "Structure.xml:3: Bodies: number_of_bodies is 1000000000 but <Bodies> holds 2 <Body> elements\n"
            "Structure.xml:19: Revolute_Joints: number_of_revolute_joints must be a non-negative integer, got \"x\"\n"
            "Phenotype.xml:3: Time_steps: number is 2 but <Time_steps> holds 1 <Step> element\n"
            "Phenotype.xml:6: Joints_controlled: number is 0 but <Joints_controlled> holds 1 <Joint> element\n");
}

TEST(ThesisXmlErrors, DuplicateNamesMissingBodySelfJointAndLoop) {
  TempFolder folder("graph");
  std::string structure = kTwoBodies;
  structure.replace(structure.find("<Name value = \"B\" />"), 20, "<Name value = \"A\" />");
  structure.replace(structure.find("</Structure>"), 12, R"(<Fixed_Joints number_of_fixed_joints = "3" >
<Joint>
<Actors actor0 = "A" actor1 = "Ghost" />
</Joint>
<Joint>
<Actors actor0 = "A" actor1 = "A" />
</Joint>
<Joint>
<Name value = "Weld" />
<Actors actor0 = "A" actor1 = "B" />
</Joint>
</Fixed_Joints>
</Structure>)");
  auto loaded = loadStructure(folder, structure);
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(messages(loaded, folder),
            "Structure.xml:12: Name: duplicate body name \"A\"\n"
            "Structure.xml:22: Actors: joint \"J\": no body named \"B\"\n"
            "Structure.xml:29: Actors: fixed joint 1: no body named \"Ghost\"\n"
            "Structure.xml:32: Actors: fixed joint 2 joins body \"A\" to itself\n"
            "Structure.xml:36: Actors: fixed joint \"Weld\": no body named \"B\"\n");
}

TEST(ThesisXmlErrors, JointsFormingALoop) {
  TempFolder folder("loop");
  std::string structure = kTwoBodies;
  structure.replace(structure.find("</Structure>"), 12, R"(<Fixed_Joints number_of_fixed_joints = "1" >
<Joint>
<Actors actor0 = "B" actor1 = "A" />
</Joint>
</Fixed_Joints>
</Structure>)");
  auto loaded = loadStructure(folder, structure);
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(messages(loaded, folder),
            "Structure.xml:28: Joint: fixed joint 1 closes a loop: \"B\" and \"A\" are already connected through other "
            "joints\n");
}

TEST(ThesisXmlErrors, MissingRequiredElementsAndAttributes) {
  TempFolder folder("required");
  const char* structure = R"(<Structure>
<Bodies number_of_bodies = "1" >
<Body>
<Name value = "A" />
<Position x = "0.0" z = "0.0" />
<Dimension x = "0.5" y = "0.5" z = "0.5" />
</Body>
</Bodies>
</Structure>
)";
  auto loaded = loadStructure(folder, structure);
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(messages(loaded, folder),
            "Structure.xml:3: Body: missing required element <Type> in <Body>\n"
            "Structure.xml:3: Body: missing required element <Mass> in <Body>\n"
            "Structure.xml:5: Position: missing required attribute \"y\" of <Position>\n");
  auto no_bodies = loadStructure(folder, "<Structure>\n</Structure>\n");
  ASSERT_FALSE(no_bodies.ok());
  EXPECT_EQ(messages(no_bodies, folder), "Structure.xml:1: Structure: missing required element <Bodies> in <Structure>\n");
}

TEST(ThesisXmlErrors, NonNumbersNanAndInfinity) {
  TempFolder folder("numbers");
  std::string structure = kTwoBodies;
  structure.replace(structure.find("<Mass value = \"1.0\" />"), 22, "<Mass value = \"heavy\" />");
  structure.replace(structure.find("y = \"3.0\""), 9, "y = \"nan\"");
  structure.replace(structure.find("<Dimension radius = \"0.5\" />"), 28, "<Dimension radius = \"inf\" />");
  auto loaded = loadStructure(folder, structure);
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(messages(loaded, folder), "Structure.xml:8: Mass: value must be a number, got \"heavy\"\n");
  structure.replace(structure.find("\"heavy\""), 7, "\"1.0\"");
  loaded = loadStructure(folder, structure);
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(messages(loaded, folder),
            "Structure.xml:14: Position: body \"B\": position must be finite numbers, got (0, nan, 0)\n"
            "Structure.xml:16: Dimension: body \"B\": radius must be a finite number, got inf\n");
}

TEST(ThesisXmlErrors, NonPositiveMassSizeRadiusZeroAxisAndLimits) {
  TempFolder folder("values");
  std::string structure = kTwoBodies;
  structure.replace(structure.find("<Mass value = \"1.0\" />"), 22, "<Mass value = \"-1.0\" />");
  structure.replace(structure.find("x = \"0.5\" y = \"0.5\""), 19, "x = \"0.5\" y = \"0.0\"");
  structure.replace(structure.find("radius = \"0.5\""), 14, "radius = \"-0.5\"");
  structure.replace(structure.find("<Axis x = \"1.0\""), 15, "<Axis x = \"0.0\"");
  structure.replace(structure.find("</Joint>"), 8, "<Limits low = \"10.0\" high = \"-10.0\" />\n</Joint>");
  auto loaded = loadStructure(folder, structure);
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(messages(loaded, folder),
            "Structure.xml:8: Mass: body \"A\": mass must be positive, got -1\n"
            "Structure.xml:9: Dimension: body \"A\": size must be positive, got (0.5, 0, 0.5)\n"
            "Structure.xml:16: Dimension: body \"B\": radius must be positive, got -0.5\n"
            "Structure.xml:24: Axis: joint \"J\": axis has zero length\n"
            "Structure.xml:25: Limits: joint \"J\": low limit 10 is above high limit -10\n");
}

TEST(ThesisXmlErrors, UnknownNamesAndBadBoolean) {
  TempFolder folder("type");
  std::string structure = kTwoBodies;
  structure.replace(structure.find("<Type value = \"sphere\" />"), 25, "<Type value = \"capsule\" />");
  const char* phenotype = R"(<Phenotype>
<Valuation_parameters>
<Time_steps number = "1">
<Step value = "5.0" />
</Time_steps>
</Valuation_parameters>
<Energy_minimized is_Controlled = "yes" />
<Penalties mode = "sometimes" />
<Controller kind = "magic" />
</Phenotype>
)";
  auto loaded = loadStructure(folder, structure, phenotype);
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(messages(loaded, folder),
            "Structure.xml:13: Type: unknown body type \"capsule\" (expected one of: box, sphere)\n"
            "Phenotype.xml:7: Energy_minimized: is_Controlled must be \"true\" or \"false\", got \"yes\"\n"
            "Phenotype.xml:8: Penalties: unknown penalty mode \"sometimes\" (expected one of: " +
                std::string(penaltyModeNames()) + ")\nPhenotype.xml:9: Controller: unknown controller kind \"magic\" " +
                "(expected one of: " + std::string(controllerKindNames()) + ")\n");
}

TEST(ThesisXmlErrors, GoalAndControlledJointNamingSomethingMissingAndBadStep) {
  TempFolder folder("task");
  const char* phenotype = R"(<Phenotype>
<Valuation_parameters>
<Time_steps number = "2">
<Step value = "5.0" />
<Step value = "0.0" />
</Time_steps>
<Joints_controlled number = "2">
<Joint name = "J" />
<Joint name = "Elbow" />
</Joints_controlled>
</Valuation_parameters>
<Bodies_controlled_in_position number = "1">
<Body>
<Name value = "Head" />
<Goal is_the_desired_position = "false" x = "0.0" y = "0.0" z = "10.0" use_x = "true" use_y = "true" use_z = "true"/>
</Body>
</Bodies_controlled_in_position>
<Bodies_controlled_in_velocity number = "1" >
<Body>
<Name value = "Tail" />
<Desired_velocity x = "0.0" y = "0.0" z = "0.0" />
</Body>
</Bodies_controlled_in_velocity>
</Phenotype>
)";
  auto loaded = loadStructure(folder, kTwoBodies, phenotype);
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(messages(loaded, folder),
            "Phenotype.xml:5: Step: time step 2 duration must be positive, got 0\n"
            "Phenotype.xml:9: Joint: controlled joint \"Elbow\" names no revolute joint of the structure\n"
            "Phenotype.xml:14: Name: position goal names a missing body \"Head\"\n"
            "Phenotype.xml:20: Name: velocity goal names a missing body \"Tail\"\n");
}

TEST(ThesisXmlErrors, GaSettingsProbabilitiesMinMaxPopulationAndGenotypeDimension) {
  TempFolder folder("ga");
  const char* inputs = R"(<Application_inputs>
<GA_settings genotype_dimension = "9"
number_of_individuals = "1"
selection_rate = "1.5"
min_mutation_probability = "0.6"
max_mutation_probability = "0.4" />
</Application_inputs>
)";
  const char* phenotype = R"(<Phenotype>
<Valuation_parameters>
<Time_steps number = "1">
<Step value = "5.0" />
</Time_steps>
<Joints_controlled number = "1">
<Joint name = "J" />
</Joints_controlled>
</Valuation_parameters>
</Phenotype>
)";
  auto loaded = loadStructure(folder, kTwoBodies, phenotype, inputs);
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(messages(loaded, folder),
            "Application_inputs.xml:2: GA_settings: genotype_dimension is 9 but the task needs 3 (1 controlled joints "
            "x 3 x 1 time steps)\n"
            "Application_inputs.xml:3: GA_settings: population size (number_of_individuals) must be at least 2, got 1\n"
            "Application_inputs.xml:4: GA_settings: selection_rate must be a probability in [0, 1], got 1.5\n"
            "Application_inputs.xml:2: GA_settings: selection_rate + discard_rate must not exceed 1, got 1.6\n"
            "Application_inputs.xml:5: GA_settings: min_mutation_probability 0.6 is above max_mutation_probability 0.4\n");
}

TEST(ThesisXmlErrors, UnknownElementsAndAttributesAreWarnings) {
  TempFolder folder("unknown");
  std::string structure = kTwoBodies;
  structure.replace(structure.find("<Mass value = \"1.0\" />"), 22, "<Mass value = \"1.0\" unit = \"kg\" />\n<Wings />");
  auto loaded = loadStructure(folder, structure);
  ASSERT_TRUE(loaded.ok()) << loaded.diagnostics().toString();
  EXPECT_EQ(messages(loaded, folder, true),
            "Structure.xml:8: Mass: warning: unknown attribute \"unit\" of <Mass> (ignored)\n"
            "Structure.xml:9: Wings: warning: unknown element <Wings> in <Body> (ignored)\n" +
                folder.path().string() +
                ":0: default task (no Phenotype.xml): warning: no joint is controlled, so there is nothing to evolve\n");
}

TEST(ThesisXmlErrors, ReportsEveryProblemAcrossFiles) {
  TempFolder folder("every");
  std::string structure = kTwoBodies;
  structure.replace(structure.find("<Mass value = \"1.0\" />"), 22, "<Mass value = \"0\" />");
  const char* inputs = "<Application_inputs>\n<GA_settings number_of_individuals = \"0\" discard_rate = \"2\" />\n"
                       "</Application_inputs>\n";
  auto loaded = loadStructure(folder, structure, "", inputs);
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.diagnostics().errorCount(), 4u) << loaded.diagnostics().toString();
}

}  // namespace
}  // namespace gac::io
