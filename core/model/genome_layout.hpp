#pragma once
// Where each gene of a genome sits: the one rule for the genome's length and for what each
// gene means, used by the task (its genome length), the simulator and the editor's sliders.
// Every gene is in [0,1]; the controller maps it into real units.
//
// Thesis controller: (step x joints + joint) x 3 + k, k = 0 amplitude, 1 frequency, 2 phase.
// Gait controller (core/model/controller_settings.hpp): per time step one frequency, then for
// every joint with genes of its own ("driver": not the right of a mirrored pair) amplitude,
// offset and phase; after the time steps, every driver's balance gains, one per signal.

#include <cstddef>
#include <string>
#include <vector>

#include "core/model/task.hpp"

namespace gac {

enum class GeneRole { Amplitude, Frequency, Phase, Offset, Gain };

struct GenomeLayout {
  ControllerKind kind = ControllerKind::Thesis;
  std::size_t steps = 0;
  std::size_t joints = 0;              // controlled joints
  std::size_t drivers = 0;             // joints with genes of their own
  std::size_t signals = 0;             // balance gains per driver (gait)
  std::vector<std::size_t> driver_of;  // per controlled joint: the driver whose genes it uses
  std::vector<bool> mirrored;          // per controlled joint: half a cycle after its driver
  std::vector<std::size_t> driver_joint;  // per driver: its controlled joint
  std::size_t length = 0;

  std::size_t amplitude(std::size_t step, std::size_t joint) const { return driverGene(step, joint, 0); }
  std::size_t phase(std::size_t step, std::size_t joint) const { return driverGene(step, joint, 2); }
  /// Thesis: the joint's own; gait: the step's shared frequency.
  std::size_t frequency(std::size_t step, std::size_t joint) const;
  /// Gait only.
  std::size_t offset(std::size_t step, std::size_t joint) const { return driverGene(step, joint, 1); }
  /// Gait only: the gain of balance signal `signal` (index into the task's signals).
  std::size_t gain(std::size_t joint, std::size_t signal) const {
    return steps * stepBlock() + driver_of[joint] * signals + signal;
  }

  /// What gene `index` is, and for which driver (controlled joint) and time step.
  struct GeneMeaning {
    GeneRole role = GeneRole::Amplitude;
    std::size_t step = 0;
    std::size_t joint = 0;             // the driver's controlled joint; 0 for a shared frequency
    bool shared = false;               // a gait frequency every joint uses
    std::size_t signal = 0;            // gains only
  };
  GeneMeaning meaning(std::size_t index) const;

 private:
  std::size_t stepBlock() const { return kind == ControllerKind::Thesis ? joints * 3 : 1 + drivers * 3; }
  // Thesis: k = 0 amplitude, 1 frequency, 2 phase; gait: 0 amplitude, 1 offset, 2 phase.
  std::size_t driverGene(std::size_t step, std::size_t joint, std::size_t k) const {
    if (kind == ControllerKind::Thesis) return (step * joints + joint) * 3 + k;
    return step * stepBlock() + 1 + driver_of[joint] * 3 + k;
  }
};

/// How the genome length comes about, for messages: "4 controlled joints x 3 x 1 time steps"
/// (thesis) or "1 frequency + 4 joints x 3 + 4 joints x 3 gains per time step..." (gait).
std::string describeGenomeLength(const Task& task);

/// The layout of `task`'s genomes. Mirrored pairs that do not name two controlled joints
/// (validation reports them) leave both joints their own genes.
GenomeLayout genomeLayout(const Task& task);

}  // namespace gac
