// Saving the environment state in the middle of contacts and going on from the file equals
// never stopping, bit for bit: the file carries Bullet's contact manifolds and the world
// orders its contacts canonically (docs/simulation.md, "Contacts in the environment state").

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "core/io/environment_state_file.hpp"
#include "core/io/project_files.hpp"
#include "core/sim/compile.hpp"
#include "core/sim/random_genome.hpp"
#include "core/sim/simulate.hpp"

namespace gac::sim {
namespace {

/// A sample's model; `thesis_controller` swaps its controller for the thesis' own.
Model sampleModel(const std::string& name, bool thesis_controller = false) {
  auto project = io::loadProject(std::filesystem::path(GAC_SOURCE_DIR) / "samples" / name);
  EXPECT_TRUE(project.ok()) << project.diagnostics().toString();
  if (thesis_controller) {
    project.value().task.controller = ControllerSettings{};
    project.value().evolution.ga.genotype_dimension = 0;
  }
  auto model = compile(project.value());
  EXPECT_TRUE(model.ok()) << model.diagnostics().toString();
  return std::move(model).value();
}

EnvironmentState timeless(EnvironmentState state) {
  state.time = 0.0;
  return state;
}

/// Whether a saved contact joins `body` and `other` ("" = the ground).
bool touches(const EnvironmentState& state, const std::string& body, const std::string& other) {
  for (const ContactState& contact : state.contacts)
    if ((contact.body_a == body && contact.body_b == other) || (contact.body_a == other && contact.body_b == body))
      return true;
  return false;
}

/// Whether a contact involves a body whose centre of mass is offset (its collider is a
/// compound shape, whose child algorithm owns the manifold).
bool touchesOffsetBody(const Model& model, const EnvironmentState& state) {
  auto offset = [&](const std::string& name) {
    if (name.empty()) return false;
    const Vec3& c = model.bodies[*model.findBody(name)].com_offset;
    return c.x != 0.0 || c.y != 0.0 || c.z != 0.0;
  };
  for (const ContactState& contact : state.contacts)
    if (offset(contact.body_a) || offset(contact.body_b)) return true;
  return false;
}

struct Continuation {
  EnvironmentState saved;        // at T, read back from its file text
  EnvironmentState continued;    // loaded at T, simulated to 2T
  EnvironmentState without_contacts;  // the same from the saved state minus its contacts
  EnvironmentState uninterrupted;     // simulated 0..2T in one go
};

/// Simulates 0..T, saves through the file format, loads into a fresh SimState and goes on
/// to 2T with the animation clock continuing; and the uninterrupted run 0..2T.
Continuation continueAfter(const Model& model, std::uint64_t seed, double seconds) {
  const std::vector<double> genome = randomGenome(model.genomeLength(), seed);
  SimOptions first;
  first.seconds = seconds;
  SimState before(model);
  simulate(model, genome, before, first);
  Continuation result;
  auto parsed = io::parseEnvironmentState(io::formatEnvironmentState(before.captureState()), "mid.state.json");
  EXPECT_TRUE(parsed.ok()) << parsed.diagnostics().toString();
  result.saved = parsed.value();
  EXPECT_EQ(result.saved, before.captureState()) << "the file must hold every bit";

  auto goOn = [&](const EnvironmentState& start) {
    SimState after(model);
    EXPECT_FALSE(after.setStartState(start, "mid.state.json").hasErrors());
    SimOptions rest;
    rest.seconds = seconds;
    rest.clock_start = start.time;
    simulate(model, genome, after, rest);
    return after.captureState();
  };
  result.continued = goOn(result.saved);
  EnvironmentState stripped = result.saved;
  stripped.contacts.clear();
  result.without_contacts = goOn(stripped);

  SimOptions whole;
  whole.seconds = 2 * seconds;
  SimState uninterrupted(model);
  simulate(model, genome, uninterrupted, whole);
  result.uninterrupted = uninterrupted.captureState();
  return result;
}

// The gait controller reads the state it continues from (its feedback), so this also checks
// that a loaded state gives the controller what an uninterrupted run would.
TEST(ContactContinuation, GaitWalkerContinuesBitForBit) {
  const Model model = sampleModel("5dof");
  ASSERT_EQ(model.layout.kind, ControllerKind::Gait);
  const Continuation run = continueAfter(model, 6, 1.0);
  ASSERT_FALSE(run.saved.contacts.empty());
  EXPECT_EQ(timeless(run.continued), timeless(run.uninterrupted));
}

TEST(ContactContinuation, WalkerContinuesBitForBit) {
  const Model model = sampleModel("5dof", true);
  const Continuation run = continueAfter(model, 6, 1.0);
  ASSERT_FALSE(run.saved.contacts.empty());
  EXPECT_TRUE(touches(run.saved, "left_foot", "") || touches(run.saved, "right_foot", ""))
      << "the walker stands on the ground at T";
  EXPECT_EQ(timeless(run.continued), timeless(run.uninterrupted));
  // Without the contact cache the same state goes on differently (why the file holds it).
  EXPECT_NE(timeless(run.without_contacts), timeless(run.uninterrupted));
}

TEST(ContactContinuation, HumanoidContinuesBitForBit) {
  const Model model = sampleModel("15dof-humanoid");
  const Continuation run = continueAfter(model, 5, 1.0);
  ASSERT_GE(run.saved.contacts.size(), 2u);
  EXPECT_TRUE(touchesOffsetBody(model, run.saved)) << "a compound collider's child manifold is saved and restored";
  EXPECT_EQ(timeless(run.continued), timeless(run.uninterrupted));
  EXPECT_NE(timeless(run.without_contacts), timeless(run.uninterrupted));
}

TEST(ContactContinuation, BallKickContinuesBitForBit) {
  const Model model = sampleModel("7dof-ball-kick");
  // Seed 14 has the right foot on the ball at T = 0.5 s.
  const Continuation run = continueAfter(model, 14, 0.5);
  EXPECT_TRUE(touches(run.saved, "ball", "right_foot"));
  EXPECT_EQ(timeless(run.continued), timeless(run.uninterrupted));
  EXPECT_NE(timeless(run.without_contacts), timeless(run.uninterrupted));
}

}  // namespace
}  // namespace gac::sim
