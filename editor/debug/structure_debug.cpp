#include "editor/debug/structure_debug.hpp"

#include "core/io/environment_state_file.hpp"
#include "core/sim/compile.hpp"

namespace gac::editor {

std::unique_ptr<StructureDebugSession> StructureDebugSession::start(const Project& project, std::string& error) {
  Result<sim::Model> compiled = sim::compile(project);
  if (!compiled) {
    error = compiled.diagnostics().toString();
    return nullptr;
  }
  auto model = std::make_unique<sim::Model>(std::move(compiled).value());
  return std::unique_ptr<StructureDebugSession>(new StructureDebugSession(project, std::move(model)));
}

StructureDebugSession::StructureDebugSession(Project project, std::unique_ptr<sim::Model> model)
    : project_(std::move(project)),
      model_(std::move(model)),
      sim_(std::make_unique<sim::SimState>(*model_)),
      real_time_(model_->scene.physics_step) {
  frame_.resize(*model_);
  velocities_.assign(model_->hinges.size(), 0.0);
  sim_->fillFrame(frame_);
}

void StructureDebugSession::advance(double seconds) {
  for (int steps = real_time_.advance(seconds); steps > 0; --steps) sim_->step();
  sim_->fillFrame(frame_);
}

void StructureDebugSession::toggleRagdoll() {
  sim_->setRagdoll(!sim_->ragdoll());
  if (!sim_->ragdoll()) applyVelocity();
}

void StructureDebugSession::selectJoint(int step) {
  int count = static_cast<int>(velocities_.size());
  if (count == 0) return;
  current_joint_ = ((current_joint_ + step) % count + count) % count;
}

bool StructureDebugSession::setCurrentJoint(int index) {
  if (index < 0 || index >= static_cast<int>(velocities_.size())) return false;
  current_joint_ = index;
  return true;
}

void StructureDebugSession::changeVelocity(double delta) {
  if (velocities_.empty()) return;
  velocities_[current_joint_] += delta;
  applyVelocity();
}

void StructureDebugSession::zeroVelocity() {
  if (velocities_.empty()) return;
  velocities_[current_joint_] = 0.0;
  applyVelocity();
}

void StructureDebugSession::applyVelocity() {
  if (velocities_.empty()) return;
  // A motor command takes the character out of ragdoll, as in the thesis' debug mode.
  if (sim_->ragdoll()) sim_->setRagdoll(false);
  for (std::size_t i = 0; i < velocities_.size(); ++i) sim_->setMotorVelocity(static_cast<int>(i), velocities_[i]);
}

void StructureDebugSession::reset() {
  sim_->reset();
  real_time_.reset();
  velocities_.assign(velocities_.size(), 0.0);
  sim_->fillFrame(frame_);
}

bool StructureDebugSession::saveEnvironment(const std::string& path, std::string& error) {
  Diagnostics problems = io::saveEnvironmentState(path, sim_->captureState());
  if (problems.hasErrors()) error = problems.toString();
  return !problems.hasErrors();
}

bool StructureDebugSession::loadEnvironment(const std::string& path, std::string& error) {
  Result<sim::EnvironmentState> loaded = io::loadEnvironmentState(path);
  if (!loaded) {
    error = loaded.diagnostics().toString();
    return false;
  }
  Diagnostics problems = sim_->setStartState(loaded.value(), path);
  if (problems.hasErrors()) {
    error = problems.toString();
    return false;
  }
  reset();
  return true;
}

std::vector<BodyPlacement> StructureDebugSession::placements() const {
  std::vector<BodyPlacement> out(frame_.positions.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i] = {frame_.positions[i], frame_.orientations[i]};
  }
  return out;
}

std::string StructureDebugSession::currentJointName() const {
  if (project_.structure.hinges.empty()) return {};
  return project_.structure.hinges[static_cast<std::size_t>(current_joint_)].name;
}

}  // namespace gac::editor
