#include "editor/evolution/gene_layout.hpp"

#include <algorithm>
#include <numbers>

#include "core/sim/controller.hpp"

namespace gac::editor {

namespace {

double toDisplayUnits(GeneKind kind, double internal) {
  // Amplitude and phase are radians inside the model, degrees for people.
  return kind == GeneKind::Frequency ? internal : internal * 180.0 / std::numbers::pi;
}

}  // namespace

std::vector<GeneInfo> describeGenes(const sim::Model& model) {
  const std::size_t joints = model.controlled_hinges.size();
  std::vector<GeneInfo> genes(model.genomeLength());
  for (std::size_t step = 0; step < model.time_steps.size(); ++step) {
    for (std::size_t joint = 0; joint < joints; ++joint) {
      for (std::size_t k = 0; k < 3; ++k) {
        GeneInfo& gene = genes[sim::geneIndex(step, joint, k, joints)];
        gene.index = sim::geneIndex(step, joint, k, joints);
        gene.joint = model.hinges[static_cast<std::size_t>(model.controlled_hinges[joint])].name;
        gene.joint_slot = joint;
        gene.step = step;
        gene.kind = static_cast<GeneKind>(k);
        gene.min = toDisplayUnits(gene.kind, model.gene_ranges[joint][k].min);
        gene.max = toDisplayUnits(gene.kind, model.gene_ranges[joint][k].max);
      }
    }
  }
  return genes;
}

const char* geneUnit(GeneKind kind) { return kind == GeneKind::Frequency ? "rad/s" : "deg"; }

const char* geneKindName(GeneKind kind) {
  switch (kind) {
    case GeneKind::Amplitude: return "amplitude";
    case GeneKind::Frequency: return "frequency";
    case GeneKind::Phase: return "phase";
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
