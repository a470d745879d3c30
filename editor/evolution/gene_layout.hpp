#pragma once
// What each gene of a genome means to a user: which joint, which time step, which parameter
// of its pattern (amplitude, frequency, phase; the gait controller's offset and balance
// gains), and its value in real units (degrees, rad/s) through the gene ranges
// (core/model/genome_layout.hpp fixes the layout).

#include <cstddef>
#include <string>
#include <vector>

#include "core/sim/model.hpp"

namespace gac::editor {

enum class GeneKind { Amplitude, Frequency, Phase, Offset, Gain };

/// One gene as the gene sliders show it.
struct GeneInfo {
  std::size_t index = 0;    // in the genome
  std::string joint;        // the controlled hinge's name ("every joint" for a gait frequency)
  std::size_t joint_slot = 0;  // index among the controlled joints
  std::size_t step = 0;     // time step, 0-based
  GeneKind kind = GeneKind::Amplitude;
  std::string signal;       // gains: the balance signal it multiplies
  double min = 0.0;         // real units (degrees or rad/s) of gene value 0
  double max = 1.0;         // real units of gene value 1
};

/// Every gene of `model`'s genomes, in genome order.
std::vector<GeneInfo> describeGenes(const sim::Model& model);

/// "deg", "rad/s" or "" (gains).
const char* geneUnit(GeneKind kind);
/// "amplitude", "frequency", "phase", "offset" or "gain".
const char* geneKindName(GeneKind kind);
/// A gene value in [0,1] in real units.
double geneToRealUnits(const GeneInfo& gene, double value);
/// Real units back to a gene value, clamped into [0,1] (a zero-width range gives 0).
double geneFromRealUnits(const GeneInfo& gene, double real);

}  // namespace gac::editor
