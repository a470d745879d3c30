// Application_inputs.xml (thesis appendix A.3): rendering flags, environment files, camera,
// structure position, scene model and GA_settings. Extensions: a `file` attribute on the two
// environment elements, extra GA_settings attributes, <Gene_ranges>, <Optimiser> (CMA-ES),
// <Project name/>, <Scene_physics> and <Editor_view>.

#include "core/io/json_locations.hpp"
#include "core/io/thesis_xml.hpp"
#include "core/model/enum_names.hpp"
#include "core/util/json_pointer.hpp"

namespace gac::io {

namespace {

using tinyxml2::XMLElement;

/// Reads <Amplitude/Frequency/Phase min max/> children into `ranges`.
void readSinusoidRanges(ElementReader& element, const std::string& path, SinusoidRanges& ranges) {
  const std::pair<const char*, std::pair<GeneRange*, const char*>> parts[] = {
      {"Amplitude", {&ranges.amplitude_deg, "/amplitude_deg"}},
      {"Frequency", {&ranges.frequency_rad_per_s, "/frequency_rad_per_s"}},
      {"Phase", {&ranges.phase_deg, "/phase_deg"}}};
  for (const auto& part : parts) {
    // Not a structured binding: clang 14 (the fuzz build) cannot capture one in a lambda.
    GeneRange& range = *part.second.first;
    const std::string range_path = path + part.second.second;
    readChild(element, part.first, range_path, [&](ElementReader& r) {
      r.number("min", range.min);
      r.number("max", range.max);
      r.file().record(range_path + "/min", r.at("min"));
      r.file().record(range_path + "/max", r.at("max"));
    });
  }
}

void readGaSettings(ElementReader& r, GaSettings& ga) {
  const std::string base = "/evolution/ga/";
  // Each attribute's own line, so that validation points at it.
  for (const tinyxml2::XMLAttribute* a = r.element().FirstAttribute(); a; a = a->Next())
    r.file().record(base + a->Name(), r.file().at(r.element(), *a));
  r.integer("genotype_dimension", ga.genotype_dimension, Need::Optional);
  r.integer("number_of_individuals", ga.number_of_individuals, Need::Optional);
  r.integer("number_of_generations", ga.number_of_generations, Need::Optional);
  r.number("selection_rate", ga.selection_rate, Need::Optional);
  r.number("discard_rate", ga.discard_rate, Need::Optional);
  r.number("mutation_probability", ga.mutation_probability, Need::Optional);
  r.number("min_mutation_probability", ga.min_mutation_probability, Need::Optional);
  r.number("max_mutation_probability", ga.max_mutation_probability, Need::Optional);
  r.number("mutation_probability_normalizer", ga.mutation_probability_normalizer, Need::Optional);
  bool dynamic = ga.mutation_mode == MutationMode::Dynamic;
  if (r.boolean("use_dynamic_mutation_probability", dynamic, Need::Optional))
    ga.mutation_mode = dynamic ? MutationMode::Dynamic : MutationMode::Static;
  r.number("a_good_solution_value", ga.good_solution_value, Need::Optional);
  r.boolean("load_generation", ga.load_generation, Need::Optional);
  r.text("generation_file", ga.generation_file, Need::Optional);
  r.unsignedInteger("seed", ga.seed, Need::Optional);
  r.integer("threads", ga.threads, Need::Optional);
  r.number("first_generation_factor", ga.first_generation_factor, Need::Optional);
  readEnum(r, "selection", ga.selection, parseSelectionMethod, selectionMethodNames(), "selection method");
  readEnum(r, "crossover", ga.crossover, parseCrossoverMethod, crossoverMethodNames(), "crossover method");
  r.number("mutation_range", ga.mutation_range, Need::Optional);
  r.number("elite_similarity_threshold", ga.elite_similarity_threshold, Need::Optional);
  r.file().record(base + "mutation_mode", r.at("use_dynamic_mutation_probability"));
  r.file().record(base + "good_solution_value", r.at("a_good_solution_value"));
}

void readGeneRanges(ElementReader& r, GaSettings& ga) {
  const std::string base = "/evolution/ga/";
  readSinusoidRanges(r, base + "gene_ranges", ga.gene_ranges);
  for (const XMLElement* joint : r.children("Joint")) {
    ElementReader joint_reader(r.file(), *joint);
    std::string name;
    joint_reader.text("name", name);
    const std::string path = base + "joint_gene_ranges/" + jsonPointerToken(name);
    r.file().record(path, joint_reader.at());
    if (ga.joint_gene_ranges.count(name))
      r.file().error(joint_reader.at("name"), "a second set of gene ranges for joint \"" + name + "\"");
    SinusoidRanges ranges = ga.gene_ranges;
    readSinusoidRanges(joint_reader, path, ranges);
    ga.joint_gene_ranges[name] = ranges;
  }
}

/// <Optimiser name="cmaes" population="0" initial_step_size="0.3" restarts="true" max_restarts="9"/>
void readOptimiser(ElementReader& r, GaSettings& ga) {
  readEnum(r, "name", ga.optimiser, parseOptimiserKind, optimiserKindNames(), "optimiser");
  r.integer("population", ga.cmaes.population, Need::Optional);
  r.number("initial_step_size", ga.cmaes.initial_step_size, Need::Optional);
  r.boolean("restarts", ga.cmaes.restarts, Need::Optional);
  r.integer("max_restarts", ga.cmaes.max_restarts, Need::Optional);
  for (const char* name : {"population", "initial_step_size", "restarts", "max_restarts"})
    r.file().record(std::string("/evolution/cmaes/") + name, r.at(name));
}

void readScenePhysics(ElementReader& r, Scene& scene) {
  readChild(r, "Gravity", "/scene/gravity", [&](ElementReader& g) { g.vec3(scene.gravity); });
  readChild(r, "Ground", "/scene/has_ground", [&](ElementReader& g) {
    g.boolean("present", scene.has_ground, Need::Optional);
    g.number("static_friction", scene.ground_static_friction, Need::Optional);
    g.number("dynamic_friction", scene.ground_dynamic_friction, Need::Optional);
    g.number("restitution", scene.ground_restitution, Need::Optional);
    g.file().record("/scene/ground_static_friction", g.at("static_friction"));
    g.file().record("/scene/ground_dynamic_friction", g.at("dynamic_friction"));
    g.file().record("/scene/ground_restitution", g.at("restitution"));
  });
  readChild(r, "Simulation", "/scene", [&](ElementReader& s) {
    s.number("physics_step", scene.physics_step, Need::Optional);
    s.number("control_interval", scene.control_interval, Need::Optional);
    s.integer("solver_iterations", scene.solver_iterations, Need::Optional);
    s.number("playback_rate", scene.playback_rate, Need::Optional);
    s.number("blow_up_speed", scene.blow_up_speed, Need::Optional);
    readEnum(s, "uncontrolled_joints", scene.uncontrolled_joints, parseUncontrolledJointMode,
             uncontrolledJointModeNames(), "uncontrolled joint mode");
    for (const char* name : {"physics_step", "control_interval", "solver_iterations", "playback_rate", "blow_up_speed"})
      s.file().record(std::string("/scene/") + name, s.at(name));
    readChild(s, "Robust_steps", "/scene/robust_steps",  // an extension
              [&](ElementReader& steps) { scene.robust_steps = readStepList(steps, "/scene/robust_steps"); });
  });
}

void readEditorView(ElementReader& r, EditorView& view) {
  readChild(r, "Orbit_target", "/view/orbit_target", [&](ElementReader& t) { t.vec3(view.orbit_target); });
  readChild(r, "Orbit", "/view", [&](ElementReader& o) {
    o.number("distance", view.orbit_distance, Need::Optional);
    o.number("yaw", view.orbit_yaw_deg, Need::Optional);
    o.number("pitch", view.orbit_pitch_deg, Need::Optional);
    o.file().record("/view/orbit_distance", o.at("distance"));
  });
}

// --- writing --------------------------------------------------------------------------------

XMLElement* addValue(XMLElement& parent, const char* name, bool value) {
  XMLElement* element = addElement(parent, name);
  element->SetAttribute("value", xmlBool(value));
  return element;
}

void setNumber(XMLElement& element, const char* name, double value) { element.SetAttribute(name, xmlNumber(value).c_str()); }

void writeSinusoidRanges(XMLElement& element, const SinusoidRanges& ranges) {
  const std::pair<const char*, const GeneRange*> parts[] = {
      {"Amplitude", &ranges.amplitude_deg}, {"Frequency", &ranges.frequency_rad_per_s}, {"Phase", &ranges.phase_deg}};
  for (const auto& [name, range] : parts) {
    XMLElement* part = addElement(element, name);
    setNumber(*part, "min", range->min);
    setNumber(*part, "max", range->max);
  }
}

void writeGaSettings(XMLElement& root, const GaSettings& ga) {
  const GaSettings defaults;
  XMLElement* element = addElement(root, "GA_settings");
  element->SetAttribute("genotype_dimension", ga.genotype_dimension);
  element->SetAttribute("number_of_individuals", ga.number_of_individuals);
  element->SetAttribute("number_of_generations", ga.number_of_generations);
  setNumber(*element, "selection_rate", ga.selection_rate);
  setNumber(*element, "discard_rate", ga.discard_rate);
  setNumber(*element, "mutation_probability", ga.mutation_probability);
  setNumber(*element, "min_mutation_probability", ga.min_mutation_probability);
  setNumber(*element, "max_mutation_probability", ga.max_mutation_probability);
  setNumber(*element, "mutation_probability_normalizer", ga.mutation_probability_normalizer);
  element->SetAttribute("use_dynamic_mutation_probability", xmlBool(ga.mutation_mode == MutationMode::Dynamic));
  setNumber(*element, "a_good_solution_value", ga.good_solution_value);
  element->SetAttribute("load_generation", xmlBool(ga.load_generation));
  // Our additions, written only when they differ from the defaults.
  if (ga.generation_file != defaults.generation_file) element->SetAttribute("generation_file", ga.generation_file.c_str());
  if (ga.seed != defaults.seed) element->SetAttribute("seed", static_cast<std::uint64_t>(ga.seed));
  if (ga.threads != defaults.threads) element->SetAttribute("threads", ga.threads);
  if (ga.first_generation_factor != defaults.first_generation_factor)
    setNumber(*element, "first_generation_factor", ga.first_generation_factor);
  if (ga.selection != defaults.selection) element->SetAttribute("selection", std::string(toString(ga.selection)).c_str());
  if (ga.crossover != defaults.crossover) element->SetAttribute("crossover", std::string(toString(ga.crossover)).c_str());
  if (ga.mutation_range != defaults.mutation_range) setNumber(*element, "mutation_range", ga.mutation_range);
  if (ga.elite_similarity_threshold != defaults.elite_similarity_threshold)
    setNumber(*element, "elite_similarity_threshold", ga.elite_similarity_threshold);

  if (ga.gene_ranges == defaults.gene_ranges && ga.joint_gene_ranges.empty()) return;
  XMLElement* ranges = addElement(root, "Gene_ranges");
  writeSinusoidRanges(*ranges, ga.gene_ranges);
  for (const auto& [joint, joint_ranges] : ga.joint_gene_ranges) {
    XMLElement* element_for_joint = addElement(*ranges, "Joint");
    element_for_joint->SetAttribute("name", joint.c_str());
    writeSinusoidRanges(*element_for_joint, joint_ranges);
  }
}

/// Only a project that does not use the GA's defaults gets the element, so thesis files stay as they are.
void writeOptimiser(XMLElement& root, const GaSettings& ga) {
  const CmaesSettings defaults;
  if (ga.optimiser == OptimiserKind::Ga && ga.cmaes == defaults) return;
  XMLElement* element = addElement(root, "Optimiser");
  element->SetAttribute("name", std::string(toString(ga.optimiser)).c_str());
  if (ga.cmaes.population != defaults.population) element->SetAttribute("population", ga.cmaes.population);
  if (ga.cmaes.initial_step_size != defaults.initial_step_size)
    setNumber(*element, "initial_step_size", ga.cmaes.initial_step_size);
  if (ga.cmaes.restarts != defaults.restarts) element->SetAttribute("restarts", xmlBool(ga.cmaes.restarts));
  if (ga.cmaes.max_restarts != defaults.max_restarts) element->SetAttribute("max_restarts", ga.cmaes.max_restarts);
}

void writeScenePhysics(XMLElement& root, const Scene& scene) {
  XMLElement* element = addElement(root, "Scene_physics");
  setVec3(*addElement(*element, "Gravity"), scene.gravity);
  XMLElement* ground = addElement(*element, "Ground");
  ground->SetAttribute("present", xmlBool(scene.has_ground));
  setNumber(*ground, "static_friction", scene.ground_static_friction);
  setNumber(*ground, "dynamic_friction", scene.ground_dynamic_friction);
  setNumber(*ground, "restitution", scene.ground_restitution);
  XMLElement* simulation = addElement(*element, "Simulation");
  setNumber(*simulation, "physics_step", scene.physics_step);
  setNumber(*simulation, "control_interval", scene.control_interval);
  simulation->SetAttribute("solver_iterations", scene.solver_iterations);
  setNumber(*simulation, "playback_rate", scene.playback_rate);
  setNumber(*simulation, "blow_up_speed", scene.blow_up_speed);
  simulation->SetAttribute("uncontrolled_joints", std::string(toString(scene.uncontrolled_joints)).c_str());
  if (!scene.robust_steps.empty()) writeStepList(*simulation, "Robust_steps", scene.robust_steps);
}

void writeEditorView(XMLElement& root, const EditorView& view) {
  XMLElement* element = addElement(root, "Editor_view");
  setVec3(*addElement(*element, "Orbit_target"), view.orbit_target);
  XMLElement* orbit = addElement(*element, "Orbit");
  setNumber(*orbit, "distance", view.orbit_distance);
  setNumber(*orbit, "yaw", view.orbit_yaw_deg);
  setNumber(*orbit, "pitch", view.orbit_pitch_deg);
}

}  // namespace

void readApplicationInputsXml(ElementReader& root, Project& project) {
  EvolutionSettings& evolution = project.evolution;
  root.file().record("/evolution", root.at());
  readChild(root, "Project", "/name", [&](ElementReader& r) { r.text("name", project.name); });
  readChild(root, "Show_rendering", "/evolution/show_rendering",
            [&](ElementReader& r) { r.boolean("value", evolution.show_rendering); });
  readChild(root, "Structure_debug", "/evolution/structure_debug",
            [&](ElementReader& r) { r.boolean("value", evolution.structure_debug); });
  readChild(root, "Load_environment", "/evolution/load_environment", [&](ElementReader& r) {
    r.boolean("value", evolution.load_environment);
    r.text("file", evolution.load_environment_file, Need::Optional);
  });
  readChild(root, "Save_environment_at_last_frame", "/evolution/save_environment_at_last_frame", [&](ElementReader& r) {
    r.boolean("value", evolution.save_environment_at_last_frame);
    r.text("file", evolution.save_environment_file, Need::Optional);
  });
  readChild(root, "Camera_settings", "/evolution/camera", [&](ElementReader& r) {
    readChild(r, "Position", "/evolution/camera/position", [&](ElementReader& p) { p.vec3(evolution.camera.position); });
    readChild(r, "Orientation", "/evolution/camera", [&](ElementReader& o) {
      o.number("roll", evolution.camera.roll_deg);
      o.number("pitch", evolution.camera.pitch_deg);
      o.number("yaw", evolution.camera.yaw_deg);
    });
  });
  readChild(root, "Structure_settings", "/evolution/structure_position", [&](ElementReader& r) {
    readChild(r, "Position", "/evolution/structure_position", [&](ElementReader& p) { p.vec3(evolution.structure_position); });
  });
  readChild(root, "Scene_environment", "/evolution/scene_model_name",
            [&](ElementReader& r) { r.text("model_name", evolution.scene_model_name); });
  readChild(root, "GA_settings", "/evolution/ga", [&](ElementReader& r) { readGaSettings(r, evolution.ga); });
  readChild(root, "Gene_ranges", "/evolution/ga/gene_ranges", [&](ElementReader& r) { readGeneRanges(r, evolution.ga); });
  readChild(root, "Optimiser", "/evolution/optimiser", [&](ElementReader& r) { readOptimiser(r, evolution.ga); });
  readChild(root, "Scene_physics", "/scene", [&](ElementReader& r) { readScenePhysics(r, project.scene); });
  readChild(root, "Editor_view", "/view", [&](ElementReader& r) { readEditorView(r, project.view); });
}

void writeApplicationInputsXml(const Project& project, tinyxml2::XMLDocument& document) {
  const EvolutionSettings& evolution = project.evolution;
  const EvolutionSettings defaults;
  XMLElement* root = addElement(document, "Application_inputs");
  if (!project.name.empty()) addElement(*root, "Project")->SetAttribute("name", project.name.c_str());
  addValue(*root, "Show_rendering", evolution.show_rendering);
  addValue(*root, "Structure_debug", evolution.structure_debug);
  XMLElement* load = addValue(*root, "Load_environment", evolution.load_environment);
  if (evolution.load_environment_file != defaults.load_environment_file)
    load->SetAttribute("file", evolution.load_environment_file.c_str());
  XMLElement* save = addValue(*root, "Save_environment_at_last_frame", evolution.save_environment_at_last_frame);
  if (evolution.save_environment_file != defaults.save_environment_file)
    save->SetAttribute("file", evolution.save_environment_file.c_str());
  XMLElement* camera = addElement(*root, "Camera_settings");
  setVec3(*addElement(*camera, "Position"), evolution.camera.position);
  XMLElement* orientation = addElement(*camera, "Orientation");
  setNumber(*orientation, "roll", evolution.camera.roll_deg);
  setNumber(*orientation, "pitch", evolution.camera.pitch_deg);
  setNumber(*orientation, "yaw", evolution.camera.yaw_deg);
  setVec3(*addElement(*addElement(*root, "Structure_settings"), "Position"), evolution.structure_position);
  addElement(*root, "Scene_environment")->SetAttribute("model_name", evolution.scene_model_name.c_str());
  writeGaSettings(*root, evolution.ga);
  writeOptimiser(*root, evolution.ga);
  if (!(project.scene == Scene{})) writeScenePhysics(*root, project.scene);
  if (!(project.view == EditorView{})) writeEditorView(*root, project.view);
}

}  // namespace gac::io
