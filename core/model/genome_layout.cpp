#include "core/model/genome_layout.hpp"

#include <algorithm>

namespace gac {

std::size_t GenomeLayout::frequency(std::size_t step, std::size_t joint) const {
  if (kind == ControllerKind::Thesis) return (step * joints + joint) * 3 + 1;
  return step * stepBlock();
}

GenomeLayout::GeneMeaning GenomeLayout::meaning(std::size_t index) const {
  GeneMeaning gene;
  const std::size_t block = stepBlock();
  if (index >= steps * block) {
    const std::size_t rest = index - steps * block;
    gene.role = GeneRole::Gain;
    gene.joint = driver_joint[rest / signals];
    gene.signal = rest % signals;
    return gene;
  }
  gene.step = index / block;
  const std::size_t within = index % block;
  if (kind == ControllerKind::Thesis) {
    gene.joint = within / 3;
    gene.role = within % 3 == 0 ? GeneRole::Amplitude : within % 3 == 1 ? GeneRole::Frequency : GeneRole::Phase;
    return gene;
  }
  if (within == 0) {
    gene.role = GeneRole::Frequency;
    gene.shared = true;
    return gene;
  }
  gene.joint = driver_joint[(within - 1) / 3];
  const std::size_t k = (within - 1) % 3;
  gene.role = k == 0 ? GeneRole::Amplitude : k == 1 ? GeneRole::Offset : GeneRole::Phase;
  return gene;
}

GenomeLayout genomeLayout(const Task& task) {
  GenomeLayout layout;
  const ControllerSettings& controller = task.controller;
  layout.kind = controller.kind;
  layout.steps = task.time_steps.size();
  layout.joints = task.controlled_joints.size();
  layout.mirrored.assign(layout.joints, false);
  std::vector<std::size_t> partner(layout.joints);
  for (std::size_t j = 0; j < layout.joints; ++j) partner[j] = j;
  if (layout.kind == ControllerKind::Gait) {
    auto slot = [&](const std::string& name) {
      const auto& joints = task.controlled_joints;
      return static_cast<std::size_t>(std::find(joints.begin(), joints.end(), name) - joints.begin());
    };
    for (const MirroredJoints& pair : controller.mirrored) {
      const std::size_t left = slot(pair.left), right = slot(pair.right);
      if (left >= layout.joints || right >= layout.joints || left == right) continue;
      if (layout.mirrored[left] || layout.mirrored[right] || partner[left] != left) continue;
      partner[right] = left;
      layout.mirrored[right] = true;
    }
    layout.signals = controller.balance.body.empty() ? 0 : controller.balance.signals.size();
  }
  layout.driver_of.assign(layout.joints, 0);
  for (std::size_t j = 0; j < layout.joints; ++j)
    if (!layout.mirrored[j]) {
      layout.driver_of[j] = layout.drivers++;
      layout.driver_joint.push_back(j);
    }
  for (std::size_t j = 0; j < layout.joints; ++j)
    if (layout.mirrored[j]) layout.driver_of[j] = layout.driver_of[partner[j]];
  layout.length = layout.kind == ControllerKind::Thesis
                      ? layout.joints * 3 * layout.steps
                      : layout.steps * (1 + layout.drivers * 3) + layout.drivers * layout.signals;
  if (layout.kind == ControllerKind::Gait && layout.joints == 0) layout.length = 0;
  return layout;
}

std::string describeGenomeLength(const Task& task) {
  const GenomeLayout layout = genomeLayout(task);
  if (layout.kind == ControllerKind::Thesis)
    return std::to_string(layout.joints) + " controlled joints x 3 x " + std::to_string(layout.steps) + " time steps";
  return std::to_string(layout.steps) + " time steps x (1 frequency + " + std::to_string(layout.drivers) +
         " joints x 3) + " + std::to_string(layout.drivers) + " joints x " + std::to_string(layout.signals) +
         " balance gains, gait controller";
}

}  // namespace gac
