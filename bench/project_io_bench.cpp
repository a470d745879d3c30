// Project files: parsing, validating and writing the largest sample (15dof-humanoid) as
// JSON and as a thesis folder's XML.

#include <benchmark/benchmark.h>

#include <filesystem>

#include "core/io/atomic_write.hpp"
#include "core/io/project_files.hpp"
#include "core/model/validation.hpp"

namespace {

const std::filesystem::path kSample = std::filesystem::path(GAC_SOURCE_DIR) / "samples" / "15dof-humanoid";

gac::Project loadSample() {
  auto loaded = gac::io::loadProject(kSample);
  if (!loaded.ok()) throw std::runtime_error(loaded.diagnostics().toString());
  return loaded.value();
}

void BM_ParseProjectJson(benchmark::State& state) {
  const std::string json = gac::io::projectToJson(loadSample());
  for (auto _ : state) benchmark::DoNotOptimize(gac::io::parseProjectJson(json, "humanoid.gac.json"));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * json.size()));
}
BENCHMARK(BM_ParseProjectJson)->Unit(benchmark::kMicrosecond);

void BM_ProjectToJson(benchmark::State& state) {
  const gac::Project project = loadSample();
  for (auto _ : state) benchmark::DoNotOptimize(gac::io::projectToJson(project));
}
BENCHMARK(BM_ProjectToJson)->Unit(benchmark::kMicrosecond);

void BM_ValidateProject(benchmark::State& state) {
  const gac::Project project = loadSample();
  for (auto _ : state) benchmark::DoNotOptimize(gac::validateProject(project));
}
BENCHMARK(BM_ValidateProject)->Unit(benchmark::kMicrosecond);

void BM_ThesisXmlFiles(benchmark::State& state) {
  const gac::Project project = loadSample();
  for (auto _ : state) benchmark::DoNotOptimize(gac::io::thesisXmlFiles(project));
}
BENCHMARK(BM_ThesisXmlFiles)->Unit(benchmark::kMicrosecond);

void BM_LoadThesisFolder(benchmark::State& state) {
  const auto folder = std::filesystem::temp_directory_path() / "gac-project-io-bench";
  if (gac::io::saveThesisFolder(loadSample(), folder).hasErrors()) throw std::runtime_error("cannot write " + folder.string());
  for (auto _ : state) benchmark::DoNotOptimize(gac::io::loadThesisFolder(folder));
  std::filesystem::remove_all(folder);
}
BENCHMARK(BM_LoadThesisFolder)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
