// A .gac.json file: parsed and validated, and when it is valid, compiled and its valuation
// planned, as `gac simulate` and `gac evolve` do before their first step (nothing validation
// accepts may crash the compiler).

#include "core/fitness/valuation_plan.hpp"
#include "core/io/project_files.hpp"
#include "core/sim/compile.hpp"
#include "fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto project = gac::io::parseProjectJson(gac::fuzz::asText(data, size), "fuzz.gac.json");
  if (!project) return 0;
  const auto model = gac::sim::compile(project.value());
  if (!model) __builtin_trap();  // validation accepted what the compiler refuses
  std::vector<std::string> bodies;
  for (const auto& body : model->bodies) bodies.push_back(body.name);
  if (!gac::fitness::ValuationPlan::compile(project.value().task, bodies)) __builtin_trap();
  return 0;
}
