#include "editor/evolution/gene_layout.hpp"

#include <algorithm>
#include <numbers>

#include "core/model/enum_names.hpp"
#include "core/model/genome_layout.hpp"

namespace gac::editor {

namespace {

double toDisplayUnits(GeneKind kind, double internal) {
  // Angles are radians inside the model, degrees for people; frequencies and gains as they are.
  return kind == GeneKind::Frequency || kind == GeneKind::Gain ? internal : internal * 180.0 / std::numbers::pi;
}

GeneKind kindOf(GeneRole role) {
  switch (role) {
    case GeneRole::Amplitude: return GeneKind::Amplitude;
    case GeneRole::Frequency: return GeneKind::Frequency;
    case GeneRole::Phase: return GeneKind::Phase;
    case GeneRole::Offset: return GeneKind::Offset;
    case GeneRole::Gain: return GeneKind::Gain;
  }
  return GeneKind::Amplitude;
}

// The gene's range in internal units, as core/sim/controller.cpp maps it.
GeneRange rangeOf(const sim::Model& model, const GenomeLayout::GeneMeaning& meaning) {
  switch (meaning.role) {
    case GeneRole::Amplitude: return model.gene_ranges[meaning.joint][0];
    case GeneRole::Frequency: return meaning.shared ? model.shared_frequency_range : model.gene_ranges[meaning.joint][1];
    case GeneRole::Phase: return model.gene_ranges[meaning.joint][2];
    case GeneRole::Offset: return model.offset_ranges[meaning.joint];
    case GeneRole::Gain: return {-model.max_balance_gain, model.max_balance_gain};
  }
  return {};
}

}  // namespace

std::vector<GeneInfo> describeGenes(const sim::Model& model) {
  std::vector<GeneInfo> genes(model.genomeLength());
  for (std::size_t index = 0; index < genes.size(); ++index) {
    const GenomeLayout::GeneMeaning meaning = model.layout.meaning(index);
    GeneInfo& gene = genes[index];
    gene.index = index;
    gene.joint = meaning.shared ? "every joint"
                                : model.hinges[static_cast<std::size_t>(model.controlled_hinges[meaning.joint])].name;
    gene.joint_slot = meaning.joint;
    gene.step = meaning.step;
    gene.kind = kindOf(meaning.role);
    if (gene.kind == GeneKind::Gain) gene.signal = toString(model.balance_signals[meaning.signal]);
    const GeneRange range = rangeOf(model, meaning);
    gene.min = toDisplayUnits(gene.kind, range.min);
    gene.max = toDisplayUnits(gene.kind, range.max);
  }
  return genes;
}

const char* geneUnit(GeneKind kind) {
  return kind == GeneKind::Frequency ? "rad/s" : kind == GeneKind::Gain ? "" : "deg";
}

const char* geneKindName(GeneKind kind) {
  switch (kind) {
    case GeneKind::Amplitude: return "amplitude";
    case GeneKind::Frequency: return "frequency";
    case GeneKind::Phase: return "phase";
    case GeneKind::Offset: return "offset";
    case GeneKind::Gain: return "gain";
  }
  return "";
}

double geneToRealUnits(const GeneInfo& gene, double value) { return gene.min + (gene.max - gene.min) * value; }

double geneFromRealUnits(const GeneInfo& gene, double real) {
  double width = gene.max - gene.min;
  if (width == 0.0) return 0.0;
  return std::clamp((real - gene.min) / width, 0.0, 1.0);
}

}  // namespace gac::editor
