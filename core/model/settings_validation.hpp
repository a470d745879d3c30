#pragma once
// The rules for the optimiser settings (GA and CMA-ES), stated once: project validation,
// the optimisers themselves, the editor's settings tab and `gac bench-ga` all use them.

#include <string>
#include <vector>

#include "core/model/evolution_settings.hpp"
#include "core/util/diagnostics.hpp"

namespace gac {

/// One broken rule: the setting's model path ("/evolution/ga/mutation_range",
/// "/evolution/cmaes/population") and what is wrong with it.
struct SettingProblem {
  std::string path;
  std::string message;
};

/// Every problem with `settings` that does not depend on the task (the genotype dimension
/// and the joint names of gene ranges are checked with the project, in validation.cpp).
std::vector<SettingProblem> gaSettingsProblems(const GaSettings& settings);

/// The same problems as errors at `where` (file and line), each naming its setting's path
/// as the element.
Diagnostics validateGaSettings(const GaSettings& settings, const SourceRef& where = {});

}  // namespace gac
