// Simulation cost on every sample: world set-up, one evaluation (and so the cost per physics
// step), and a bare Bullet multibody loop over the same world for the humanoid, so that our
// evaluation's overhead is a ratio measured in one run:
//   build/bin/sim_bench --benchmark_filter=Humanoid
// The bare loop rebuilds the same btMultiBody world with the same motors and limits (our
// one-body rows, core/sim/joint_motor.hpp and joint_limit.hpp) and collision rules directly and steps it with the same motor targets, with no frames,
// observers or checks; "same_bits" = 1 says both ended in bit-identical states. It uses our
// canonical contact order (core/sim/canonical_order.hpp: the dispatcher and world subclasses
// and Bullet's deterministic-pairs flag) because that order is part of the physics: with
// plain Bullet classes the contact rows come in another order and the bits differ. Its cost
// is measured separately (docs/simulation.md, "Performance").

#include <benchmark/benchmark.h>
#include <time.h>

#include <btBulletDynamicsCommon.h>

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/io/project_files.hpp"
#include "core/sim/canonical_order.hpp"
#include "core/sim/compile.hpp"
#include "core/sim/controller.hpp"
#include "core/sim/joint_limit.hpp"
#include "core/sim/joint_motor.hpp"
#include "core/sim/random_genome.hpp"
#include "core/sim/simulate.hpp"

namespace {

using namespace gac;

const sim::Model& sampleModel(const std::string& name) {
  static std::map<std::string, std::unique_ptr<sim::Model>> cache;
  auto& slot = cache[name];
  if (!slot) {
    auto project = io::loadProject(std::string(GAC_SOURCE_DIR) + "/samples/" + name);
    if (!project) throw std::runtime_error(project.diagnostics().toString());
    auto model = sim::compile(project.value());
    if (!model) throw std::runtime_error(model.diagnostics().toString());
    slot = std::make_unique<sim::Model>(std::move(model).value());
  }
  return *slot;
}

const char* const kSamples[] = {"1dof", "3dof", "5dof", "7dof", "7dof-ball-kick", "11dof", "15dof-humanoid", "quadruped-8dof"};

void worldSetup(benchmark::State& bench, const std::string& sample) {
  const sim::Model& model = sampleModel(sample);
  sim::SimState state(model);
  for (auto _ : bench) state.reset();
}

void evaluation(benchmark::State& bench, const std::string& sample) {
  const sim::Model& model = sampleModel(sample);
  sim::SimState state(model);
  std::uint64_t seed = 1;
  std::int64_t steps = 0;
  for (auto _ : bench) {
    const sim::SimResult result = simulate(model, sim::randomGenome(model.genomeLength(), seed++ % 8 + 1), state);
    steps += result.steps;
    benchmark::DoNotOptimize(result.final_frame.com);
  }
  bench.counters["us_per_step"] =
      benchmark::Counter(static_cast<double>(steps) * 1e-6, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// ---- the bare loop ------------------------------------------------------------------

btVector3 bt(const Vec3& v) { return btVector3(btScalar(v.x), btScalar(v.y), btScalar(v.z)); }
btQuaternion bt(const Quat& q) { return btQuaternion(btScalar(q.x), btScalar(q.y), btScalar(q.z), btScalar(q.w)); }

struct PairFilter : btOverlapFilterCallback {
  explicit PairFilter(const sim::Model& m) : model(m) {}
  bool needBroadphaseCollision(btBroadphaseProxy* a, btBroadphaseProxy* b) const override {
    if (!(a->m_collisionFilterGroup & b->m_collisionFilterMask) || !(b->m_collisionFilterGroup & a->m_collisionFilterMask))
      return false;
    const int i = static_cast<btCollisionObject*>(a->m_clientObject)->getUserIndex();
    const int j = static_cast<btCollisionObject*>(b->m_clientObject)->getUserIndex();
    return i < 0 || j < 0 || !model.collisionExcluded(i, j);
  }
  const sim::Model& model;
};

/// The humanoid's world in plain Bullet, built and stepped the way SimState does it.
struct BareWorld {
  explicit BareWorld(const sim::Model& m) : model(m), filter(m) {
    for (const sim::ModelBody& body : m.bodies) {
      std::unique_ptr<btCollisionShape> shape;
      if (body.shape == BodyShape::Sphere) shape = std::make_unique<btSphereShape>(btScalar(body.radius));
      else {
        auto box = std::make_unique<btBoxShape>(bt(body.half_extents));
        box->setMargin(btScalar(std::min(0.04, 0.25 * std::min({body.half_extents.x, body.half_extents.y, body.half_extents.z}))));
        shape = std::move(box);
      }
      std::unique_ptr<btCompoundShape> shifted;
      if (!body.is_static && (body.com_offset.x != 0 || body.com_offset.y != 0 || body.com_offset.z != 0)) {
        shifted = std::make_unique<btCompoundShape>(false, 1);
        btTransform local = btTransform::getIdentity();
        local.setOrigin(-bt(body.com_offset));
        shifted->addChildShape(local, shape.get());
      }
      shapes.push_back(std::move(shape));
      shifted_shapes.push_back(std::move(shifted));
    }
  }
  ~BareWorld() { clear(); }

  void clear() {
    world.reset();
    motors.clear();
    limits.clear();
    colliders.clear();
    statics.clear();
    bodies.clear();
    solver.reset();
    broadphase.reset();
    dispatcher.reset();
  }

  void build() {
    clear();
    dispatcher = std::make_unique<sim::CanonicalDispatcher>(&configuration);
    broadphase = std::make_unique<btDbvtBroadphase>();
    broadphase->getOverlappingPairCache()->setOverlapFilterCallback(&filter);
    solver = std::make_unique<sim::ResponseSolver>();
    world = std::make_unique<sim::CanonicalIslandWorld>(dispatcher.get(), broadphase.get(), solver.get(), &configuration);
    world->setGravity(bt(model.scene.gravity));
    world->getSolverInfo().m_numIterations = model.scene.solver_iterations;
    world->getDispatchInfo().m_deterministicOverlappingPairs = true;
    const int static_group = btBroadphaseProxy::StaticFilter;
    const int static_mask = btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter;
    auto addStatic = [&](btCollisionShape* shape, const btTransform& where, int index) {
      auto object = std::make_unique<btCollisionObject>();
      object->setCollisionShape(shape);
      object->setWorldTransform(where);
      object->setFriction(btScalar(model.scene.ground_dynamic_friction));
      object->setRestitution(btScalar(model.scene.ground_restitution));
      object->setUserIndex(index);
      world->addCollisionObject(object.get(), static_group, static_mask);
      statics.push_back(std::move(object));
    };
    if (model.scene.has_ground) addStatic(&ground, btTransform::getIdentity(), -1);
    for (std::size_t b = 0; b < model.bodies.size(); ++b)
      if (model.bodies[b].is_static)
        addStatic(shapes[b].get(), btTransform(bt(model.bodies[b].orientation), bt(model.bodies[b].position)), int(b));
    colliders.resize(model.bodies.size());
    for (const sim::ModelGroup& group : model.groups) {
      const sim::ModelBody& root = model.bodies[group.root_body];
      auto body = std::make_unique<btMultiBody>(int(group.links.size()), btScalar(root.mass), bt(root.inertia), false, false);
      for (std::size_t i = 0; i < group.links.size(); ++i) {
        const sim::ModelLink& link = group.links[i];
        const sim::ModelBody& b = model.bodies[link.body];
        if (link.hinge < 0)
          body->setupFixed(int(i), btScalar(b.mass), bt(b.inertia), link.parent_link, bt(link.rot_parent_to_this),
                           bt(link.parent_com_to_pivot), bt(link.pivot_to_com));
        else
          body->setupRevolute(int(i), btScalar(b.mass), bt(b.inertia), link.parent_link, bt(link.rot_parent_to_this),
                              bt(link.axis_in_link), bt(link.parent_com_to_pivot), bt(link.pivot_to_com), true);
      }
      body->finalizeMultiDof();
      body->setBaseWorldTransform(btTransform(bt(root.orientation), bt(root.com_position)));
      body->setLinearDamping(0);
      body->setAngularDamping(0);
      body->setHasSelfCollision(true);
      body->setCanSleep(false);
      world->addMultiBody(body.get());
      for (int link = -1; link < int(group.links.size()); ++link) {
        const int index = link < 0 ? group.root_body : group.links[link].body;
        auto collider = std::make_unique<btMultiBodyLinkCollider>(body.get(), link);
        collider->setCollisionShape(shifted_shapes[index] ? static_cast<btCollisionShape*>(shifted_shapes[index].get())
                                                          : shapes[index].get());
        collider->setUserIndex(index);
        collider->setFriction(1);
        collider->setRestitution(group.links.empty() ? 1 : 0);
        collider->setActivationState(DISABLE_DEACTIVATION);
        collider->setContactProcessingThreshold(btScalar(0.001));  // as core/sim/bullet_world.cpp
        if (link < 0) body->setBaseCollider(collider.get());
        else body->getLink(link).m_collider = collider.get();
        colliders[index] = std::move(collider);
      }
      bodies.push_back(std::move(body));
    }
    btAlignedObjectArray<btQuaternion> rotations;
    btAlignedObjectArray<btVector3> origins;
    for (auto& body : bodies) body->updateCollisionObjectWorldTransforms(rotations, origins);
    for (auto& collider : colliders)
      if (collider) world->addCollisionObject(collider.get(), btBroadphaseProxy::DefaultFilter, btBroadphaseProxy::AllFilter);
    for (std::size_t h = 0; h < model.hinges.size(); ++h) {
      const sim::ModelHinge& hinge = model.hinges[h];
      btMultiBody* body = bodies[hinge.group].get();
      if (hinge.limited) {
        auto limit = std::make_unique<sim::JointLimit>(*solver, body, hinge.link, btScalar(hinge.limit_low),
                                                       btScalar(hinge.limit_high));
        limit->setMaxAppliedImpulse(btScalar(1e12));
        world->addMultiBodyConstraint(limit.get());
        limits.push_back(std::move(limit));
      }
      const bool driven = hinge.controlled >= 0 || model.scene.uncontrolled_joints == UncontrolledJointMode::Hold;
      auto motor = std::make_unique<sim::JointMotor>(*solver, body, hinge.link,
                                                     driven ? btScalar(hinge.max_force * model.scene.physics_step) : 0);
      world->addMultiBodyConstraint(motor.get());
      motors.push_back(std::move(motor));
    }
  }

  /// Steps a whole evaluation with the controller's targets; returns the root's final x.
  btScalar run(const std::vector<sim::Sinusoid>& sinusoids) {
    build();
    const double h = model.scene.physics_step;
    const auto steps = static_cast<int>(std::llround(model.duration / h));
    const std::size_t joints = model.controlled_hinges.size();
    for (int step = 0; step < steps; ++step) {
      if (step % model.steps_per_control == 0) {
        const double t = step * h;
        const std::size_t time_step = sim::timeStepAt(model, t);
        for (std::size_t j = 0; j < joints; ++j)
          motors[model.controlled_hinges[j]]->setVelocityTarget(
              btScalar(sim::motorTargetVelocity(sinusoids[time_step * joints + j], t, model.control_interval)));
      }
      world->stepSimulation(btScalar(h), 0, btScalar(h));
    }
    return bodies[0]->getBasePos().x();
  }

  const sim::Model& model;
  PairFilter filter;
  btDefaultCollisionConfiguration configuration;
  btStaticPlaneShape ground{btVector3(0, 1, 0), 0};
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btCompoundShape>> shifted_shapes;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<sim::ResponseSolver> solver;
  std::unique_ptr<btMultiBodyDynamicsWorld> world;
  std::vector<std::unique_ptr<btMultiBody>> bodies;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<std::unique_ptr<btCollisionObject>> statics;
  std::vector<std::unique_ptr<sim::JointMotor>> motors;
  std::vector<std::unique_ptr<sim::JointLimit>> limits;
};

double threadCpuSeconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

// Our evaluation and the bare loop, alternating on the same genomes inside one benchmark so
// that a busy machine slows both alike; counters give each one's CPU time per evaluation,
// their ratio, and whether they ended in the same bits.
void BM_HumanoidOverhead(benchmark::State& bench) {
  const sim::Model& model = sampleModel("15dof-humanoid");
  BareWorld bare(model);
  sim::SimState state(model);
  const std::string& root = model.bodies[model.groups[0].root_body].name;
  std::uint64_t seed = 0;
  double ours = 0.0;
  double plain = 0.0;
  bool same_bits = true;
  for (auto _ : bench) {
    const auto genome = sim::randomGenome(model.genomeLength(), seed % 8 + 1);
    btScalar bare_x = 0;
    sim::SimResult result;
    auto runBare = [&] {
      const double start = threadCpuSeconds();
      bare_x = bare.run(sim::decodeGenome(model, genome).sinusoids);
      plain += threadCpuSeconds() - start;
    };
    auto runOurs = [&] {
      const double start = threadCpuSeconds();
      result = simulate(model, genome, state);
      ours += threadCpuSeconds() - start;
    };
    if (seed++ % 2 == 0) {
      runBare();
      runOurs();
    } else {
      runOurs();
      runBare();
    }
    for (const sim::BodyState& body : state.captureState().bodies)
      if (body.name == root) same_bits = same_bits && body.com_position[0] == bare_x;
  }
  const double n = static_cast<double>(bench.iterations());
  bench.counters["ours_ms"] = 1e3 * ours / n;
  bench.counters["bare_ms"] = 1e3 * plain / n;
  bench.counters["ratio"] = ours / plain;
  bench.counters["same_bits"] = same_bits ? 1 : 0;
}

void registerAll() {
  for (const char* sample : kSamples) {
    benchmark::RegisterBenchmark((std::string("BM_WorldSetup/") + sample).c_str(), worldSetup, std::string(sample));
    benchmark::RegisterBenchmark((std::string("BM_Evaluation/") + sample).c_str(), evaluation, std::string(sample))
        ->Unit(benchmark::kMillisecond);
  }
  benchmark::RegisterBenchmark("BM_HumanoidOverhead", BM_HumanoidOverhead)->Unit(benchmark::kMillisecond);
}

}  // namespace

int main(int argc, char** argv) {
  registerAll();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
