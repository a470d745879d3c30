#include "core/io/generation_file.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/ga/optimiser.hpp"
#include "core/util/hashing.hpp"
#include "core/io/atomic_write.hpp"
#include "core/io/json_reading.hpp"

namespace gac::io {

using nlohmann::json;

namespace {

constexpr const char* kFormatName = "gac-generation";

/// JSON numbers for finite doubles (nlohmann prints the shortest text that reads back
/// exactly); "inf", "-inf", "nan" otherwise, which JSON numbers cannot hold.
json doubleToJson(double value) {
  if (std::isfinite(value)) return value;
  if (std::isnan(value)) return "nan";
  return value > 0 ? "inf" : "-inf";
}

json individualToJson(const ga::Individual& individual) {
  json terms = json::array();
  for (double term : individual.result.terms) terms.push_back(doubleToJson(term));
  json genome = json::array();
  for (double gene : individual.genome) genome.push_back(gene);
  json object = json::object();
  object["fitness"] = doubleToJson(individual.result.fitness);
  object["terms"] = std::move(terms);
  object["genome"] = std::move(genome);
  return object;
}

json doublesToJson(const std::vector<double>& values) {
  json array = json::array();
  for (double value : values) array.push_back(doubleToJson(value));
  return array;
}

/// The "cmaes" member: the search state, one matrix row per line.
std::string cmaesStateToText(const ga::CmaesState& state) {
  const std::size_t n = state.mean.size();
  auto matrix = [&](const std::vector<double>& values) {
    std::string text = "[";
    for (std::size_t row = 0; row < n; ++row) {
      std::vector<double> entries(values.begin() + static_cast<std::ptrdiff_t>(row * n),
                                  values.begin() + static_cast<std::ptrdiff_t>((row + 1) * n));
      text += (row == 0 ? "\n      " : ",\n      ") + doublesToJson(entries).dump();
    }
    return text + "\n    ]";
  };
  std::ostringstream out;
  out << "{\n"
      << "    \"restart\": " << state.restart << ",\n"
      << "    \"population\": " << state.population << ",\n"
      << "    \"iteration\": " << state.iteration << ",\n"
      << "    \"eigen_iteration\": " << state.eigen_iteration << ",\n"
      << "    \"sigma\": " << doubleToJson(state.sigma).dump() << ",\n"
      << "    \"mean\": " << doublesToJson(state.mean).dump() << ",\n"
      << "    \"sigma_path\": " << doublesToJson(state.sigma_path).dump() << ",\n"
      << "    \"rank_one_path\": " << doublesToJson(state.rank_one_path).dump() << ",\n"
      << "    \"covariance\": " << matrix(state.covariance) << ",\n"
      << "    \"axes\": " << matrix(state.axes) << ",\n"
      << "    \"axis_lengths\": " << doublesToJson(state.axis_lengths).dump() << ",\n"
      << "    \"recent_best\": " << doublesToJson(state.recent_best).dump() << ",\n"
      << "    \"restart_best\": " << doubleToJson(state.restart_best).dump() << ",\n"
      << "    \"latest_spread\": " << doubleToJson(state.latest_spread).dump() << ",\n"
      << "    \"stale_iterations\": " << state.stale_iterations << ",\n"
      << "    \"last_restart_reason\": " << json(state.last_restart_reason).dump() << ",\n"
      << "    \"converged\": " << (state.converged ? "true" : "false") << ",\n"
      << "    \"best_generation\": " << state.best_generation << ",\n"
      << "    \"best\": " << individualToJson(state.best).dump() << "\n"
      << "  }";
  return out.str();
}

/// One individual {"fitness", "terms", "genome"} of `dimension` genes in [0,1].
ga::Individual readIndividual(JsonDocumentReader& reader, const Json& entry, const std::string& pointer, std::size_t dimension) {
  ga::Individual individual;
  if (!entry.is_object()) {
    reader.error(pointer, "expected an object");
    return individual;
  }
  const Json* fitness = reader.member(entry, pointer, "fitness");
  const Json* genome = reader.member(entry, pointer, "genome");
  if (fitness) reader.numberOrSpecial(*fitness, pointer + "/fitness", individual.result.fitness);
  if (genome && reader.numberList(*genome, pointer + "/genome", individual.genome, true)) {
    if (individual.genome.size() != dimension)
      reader.error(pointer + "/genome", "has " + std::to_string(individual.genome.size()) +
                                            " genes, \"dimension\" says " + std::to_string(dimension));
    for (std::size_t g = 0; g < individual.genome.size(); ++g)
      if (!(individual.genome[g] >= 0.0 && individual.genome[g] <= 1.0)) {
        reader.error(pointer + "/genome/" + std::to_string(g), "a gene must be in [0,1]");
        break;
      }
  }
  if (const auto terms = entry.find("terms"); terms != entry.end())
    reader.numberList(*terms, pointer + "/terms", individual.result.terms, true);
  return individual;
}

void readIndividuals(JsonDocumentReader& reader, const Json& individuals, ga::GenerationSnapshot& snapshot) {
  if (!individuals.is_array()) {
    reader.error("/individuals", "expected an array");
    return;
  }
  for (std::size_t i = 0; i < individuals.size(); ++i) {
    const std::string pointer = "/individuals/" + std::to_string(i);
    if (!individuals[i].is_object()) {
      reader.error(pointer, "expected an object");
      continue;
    }
    snapshot.population.individuals.push_back(readIndividual(reader, individuals[i], pointer, snapshot.dimension));
  }
  if (individuals.empty()) reader.error("/individuals", "holds no individual");
}

/// The "cmaes" member (format_version 2): CMA-ES's search state for `dimension` genes.
ga::CmaesState readCmaesState(JsonDocumentReader& reader, const Json& object, std::size_t dimension) {
  const std::string at = "/cmaes";
  ga::CmaesState state;
  if (!object.is_object()) {
    reader.error(at, "expected an object");
    return state;
  }
  reader.integerMember(object, at, "restart", state.restart);
  reader.integerMember(object, at, "population", state.population);
  reader.integerMember(object, at, "iteration", state.iteration);
  reader.integerMember(object, at, "eigen_iteration", state.eigen_iteration);
  reader.integerMember(object, at, "stale_iterations", state.stale_iterations);
  reader.integerMember(object, at, "best_generation", state.best_generation);
  auto number = [&](const char* key, double& out) {
    if (const Json* value = reader.member(object, at, key)) reader.numberOrSpecial(*value, at + "/" + key, out);
  };
  number("sigma", state.sigma);
  number("restart_best", state.restart_best);
  number("latest_spread", state.latest_spread);
  auto vector = [&](const char* key, std::vector<double>& out, std::size_t size) {
    const Json* value = reader.member(object, at, key);
    if (!value || !reader.numberList(*value, at + "/" + key, out, true)) return;
    if (size != 0 && out.size() != size)
      reader.error(at + "/" + key, "has " + std::to_string(out.size()) + " numbers, want " + std::to_string(size));
  };
  auto matrix = [&](const char* key, std::vector<double>& out) {
    const Json* value = reader.member(object, at, key);
    if (!value) return;
    if (!value->is_array() || value->size() != dimension) {
      reader.error(at + "/" + key, "expected " + std::to_string(dimension) + " rows");
      return;
    }
    out.clear();
    for (std::size_t row = 0; row < dimension; ++row) {
      std::vector<double> entries;
      const std::string pointer = at + "/" + key + "/" + std::to_string(row);
      if (!reader.numberList((*value)[row], pointer, entries, true)) return;
      if (entries.size() != dimension) {
        reader.error(pointer, "expected " + std::to_string(dimension) + " numbers");
        return;
      }
      out.insert(out.end(), entries.begin(), entries.end());
    }
  };
  vector("mean", state.mean, dimension);
  vector("sigma_path", state.sigma_path, dimension);
  vector("rank_one_path", state.rank_one_path, dimension);
  matrix("covariance", state.covariance);
  matrix("axes", state.axes);
  vector("axis_lengths", state.axis_lengths, dimension);
  vector("recent_best", state.recent_best, 0);
  if (const Json* reason = reader.member(object, at, "last_restart_reason")) {
    if (reason->is_string()) state.last_restart_reason = reason->get<std::string>();
    else reader.error(at + "/last_restart_reason", "expected a string");
  }
  if (const Json* converged = reader.member(object, at, "converged")) {
    if (converged->is_boolean()) state.converged = converged->get<bool>();
    else reader.error(at + "/converged", "expected true or false");
  }
  if (const Json* best = reader.member(object, at, "best"))
    state.best = readIndividual(reader, *best, at + "/best", dimension);
  return state;
}

}  // namespace

std::string formatGenerationFile(const ga::GenerationSnapshot& snapshot) {
  json locks = json::array();
  for (const ga::LockedGene& lock : snapshot.locked_genes)
    locks.push_back(json{{"index", lock.index}, {"value", lock.value}});
  std::ostringstream out;
  out << "{\n"
      << "  \"format\": \"" << kFormatName << "\",\n"
      << "  \"format_version\": " << (snapshot.cmaes ? 2 : 1) << ",\n"
      << "  \"generation\": " << snapshot.population.generation << ",\n"
      << "  \"dimension\": " << snapshot.dimension << ",\n"
      << "  \"seed\": " << snapshot.seed << ",\n"
      << "  \"settings_hash\": \"" << toHex(snapshot.settings_hash) << "\",\n"
      << "  \"evaluations\": " << snapshot.evaluations << ",\n"
      << "  \"seconds\": " << doubleToJson(snapshot.seconds).dump() << ",\n"
      << "  \"term_names\": " << json(snapshot.term_names).dump() << ",\n"
      << "  \"locked_genes\": " << locks.dump() << ",\n"
      << "  \"individuals\": [";
  // One individual per line keeps the file readable and diffable.
  const auto& individuals = snapshot.population.individuals;
  for (std::size_t i = 0; i < individuals.size(); ++i)
    out << (i == 0 ? "\n    " : ",\n    ") << individualToJson(individuals[i]).dump();
  out << "\n  ]";
  if (snapshot.cmaes)
    out << ",\n  \"optimiser\": \"cmaes\",\n  \"cmaes\": " << cmaesStateToText(*snapshot.cmaes);
  out << "\n}\n";
  return out.str();
}

Result<ga::GenerationSnapshot> parseGenerationFile(std::string_view text, const std::string& file) {
  JsonDocumentReader reader(text, file);
  if (!reader.ok()) return Result<ga::GenerationSnapshot>::failure(std::move(reader.diagnostics()));
  const Json& document = reader.root();
  ga::GenerationSnapshot snapshot;
  if (const Json* format = reader.member(document, "", "format");
      format && !(format->is_string() && format->get<std::string>() == kFormatName))
    reader.error("/format", std::string("expected \"") + kFormatName + "\" (not a generation file)");
  int version = 0;
  if (reader.integerMember(document, "", "format_version", version) &&
      (version < 1 || version > kGenerationFileVersion))
    reader.error("/format_version", "version " + std::to_string(version) +
                                        " is not supported (newest: " +
                                        std::to_string(kGenerationFileVersion) + ")");
  if (reader.integerMember(document, "", "generation", snapshot.population.generation) &&
      snapshot.population.generation < 1)
    reader.error("/generation", "must be at least 1");
  reader.integerMember(document, "", "dimension", snapshot.dimension);
  reader.integerMember(document, "", "seed", snapshot.seed);
  reader.integerMember(document, "", "evaluations", snapshot.evaluations);
  if (const Json* hash = reader.member(document, "", "settings_hash")) {
    const bool valid = hash->is_string() && hash->get<std::string>().size() == 16 &&
                       hash->get<std::string>().find_first_not_of("0123456789abcdef") ==
                           std::string::npos;
    if (valid) snapshot.settings_hash = std::stoull(hash->get<std::string>(), nullptr, 16);
    else reader.error("/settings_hash", "expected 16 lower-case hex digits");
  }
  if (const Json* seconds = reader.member(document, "", "seconds"))
    reader.numberOrSpecial(*seconds, "/seconds", snapshot.seconds);
  if (const auto names = document.find("term_names"); names != document.end()) {
    if (names->is_array() && std::all_of(names->begin(), names->end(),
                                         [](const Json& n) { return n.is_string(); }))
      snapshot.term_names = names->get<std::vector<std::string>>();
    else reader.error("/term_names", "expected an array of strings");
  }
  if (const auto locks = document.find("locked_genes"); locks != document.end()) {
    if (!locks->is_array()) reader.error("/locked_genes", "expected an array");
    else
      for (std::size_t i = 0; i < locks->size(); ++i) {
        const std::string pointer = "/locked_genes/" + std::to_string(i);
        const Json& entry = (*locks)[i];
        if (!entry.is_object()) {
          reader.error(pointer, "expected an object {\"index\", \"value\"}");
          continue;
        }
        ga::LockedGene lock;
        reader.integerMember(entry, pointer, "index", lock.index);
        if (const Json* value = reader.member(entry, pointer, "value"))
          reader.numberOrSpecial(*value, pointer + "/value", lock.value);
        if (lock.index >= snapshot.dimension) reader.error(pointer + "/index", "is not a gene index");
        snapshot.locked_genes.push_back(lock);
      }
  }
  if (const Json* individuals = reader.member(document, "", "individuals"))
    readIndividuals(reader, *individuals, snapshot);
  if (const auto cmaes = document.find("cmaes"); cmaes != document.end()) {
    if (version < 2) reader.error("/cmaes", "a CMA-ES state needs format_version 2");
    snapshot.cmaes = readCmaesState(reader, *cmaes, snapshot.dimension);
  }
  if (const auto optimiser = document.find("optimiser"); optimiser != document.end()) {
    const bool cmaes = optimiser->is_string() && optimiser->get<std::string>() == "cmaes";
    const bool ga = optimiser->is_string() && optimiser->get<std::string>() == "ga";
    if (!cmaes && !ga) reader.error("/optimiser", "expected \"ga\" or \"cmaes\"");
    else if (cmaes != snapshot.cmaes.has_value())
      reader.error("/optimiser", cmaes ? "says cmaes but there is no \"cmaes\" state" : "says ga but there is a \"cmaes\" state");
  } else if (snapshot.cmaes) {
    reader.error("/cmaes", "a CMA-ES state needs \"optimiser\": \"cmaes\"");
  }
  if (reader.diagnostics().hasErrors())
    return Result<ga::GenerationSnapshot>::failure(std::move(reader.diagnostics()));
  return Result<ga::GenerationSnapshot>(std::move(snapshot), std::move(reader.diagnostics()));
}

Diagnostics writeGenerationFile(const std::filesystem::path& path,
                                const ga::GenerationSnapshot& snapshot) {
  return writeFileAtomically(path, formatGenerationFile(snapshot));
}

Result<ga::GenerationSnapshot> readGenerationFile(const std::filesystem::path& path) {
  const Result<std::string> text = readTextFile(path);
  if (!text) return Result<ga::GenerationSnapshot>::failure(text.diagnostics());
  return parseGenerationFile(text.value(), path.string());
}

Diagnostics loadGenerationFile(ga::Optimiser& algorithm, const std::filesystem::path& path) {
  const auto snapshot = readGenerationFile(path);
  if (!snapshot) return snapshot.diagnostics();
  Diagnostics diagnostics = snapshot.diagnostics();
  const Diagnostics loaded = algorithm.loadGeneration(snapshot.value());
  for (Diagnostic item : loaded.items()) {
    item.where.file = path.string();  // the algorithm does not know where the snapshot came from
    diagnostics.add(std::move(item));
  }
  return diagnostics;
}

void GenerationFileObserver::onGeneration(const ga::GenerationStats&, const ga::Population&) {
  diagnostics_.append(writeGenerationFile(path_, algorithm_.snapshot()));
}

}  // namespace gac::io
