#include "core/io/run_files.hpp"

#include <cmath>

#include <nlohmann/json.hpp>

#include "core/io/atomic_write.hpp"

namespace gac::io {

namespace {

using ordered_json = nlohmann::ordered_json;

int lineOf(std::string_view text, std::size_t byte) {
  int line = 1;
  for (std::size_t i = 0; i < byte && i < text.size(); ++i)
    if (text[i] == '\n') ++line;
  return line;
}

ordered_json termsObject(const std::vector<std::string>& names, const std::vector<double>& values) {
  ordered_json terms = ordered_json::object();
  for (std::size_t i = 0; i < names.size() && i < values.size(); ++i) terms[names[i]] = values[i];
  return terms;
}

ordered_json optionalNumber(const std::optional<double>& value) {
  return value ? ordered_json(*value) : ordered_json(nullptr);
}

// Reads typed members of a JSON object, collecting a diagnostic for each one missing or wrong.
class MemberReader {
 public:
  MemberReader(const ordered_json& object, const std::string& file, Diagnostics& diagnostics)
      : object_(object), file_(file), diagnostics_(diagnostics) {}

  const ordered_json* find(const char* key, bool required = true) {
    auto found = object_.find(key);
    if (found == object_.end()) {
      if (required) diagnostics_.error({file_, 0, std::string("/") + key}, "missing member");
      return nullptr;
    }
    return &*found;
  }

  template <typename T>
  void number(const char* key, T& out) {
    const ordered_json* value = find(key);
    if (!value) return;
    if (!value->is_number()) {
      diagnostics_.error({file_, 0, std::string("/") + key}, "must be a number");
      return;
    }
    out = value->get<T>();
  }

  void boolean(const char* key, bool& out) {
    const ordered_json* value = find(key, false);
    if (!value) return;
    if (!value->is_boolean()) {
      diagnostics_.error({file_, 0, std::string("/") + key}, "must be true or false");
      return;
    }
    out = value->get<bool>();
  }

  void numbers(const char* key, std::vector<double>& out) {
    const ordered_json* value = find(key);
    if (!value) return;
    if (!value->is_array()) {
      diagnostics_.error({file_, 0, std::string("/") + key}, "must be a list of numbers");
      return;
    }
    for (std::size_t i = 0; i < value->size(); ++i) {
      if (!(*value)[i].is_number()) {
        diagnostics_.error({file_, 0, std::string("/") + key + "/" + std::to_string(i)}, "must be a number");
        continue;
      }
      out.push_back((*value)[i].get<double>());
    }
  }

 private:
  const ordered_json& object_;
  const std::string& file_;
  Diagnostics& diagnostics_;
};

Result<ordered_json> parseObject(std::string_view text, const std::string& file) {
  Diagnostics diagnostics;
  try {
    ordered_json document = ordered_json::parse(text.begin(), text.end());
    if (!document.is_object()) {
      diagnostics.error({file, 1, ""}, "must be a JSON object");
      return Result<ordered_json>::failure(diagnostics);
    }
    return Result<ordered_json>(std::move(document));
  } catch (const ordered_json::parse_error& error) {
    diagnostics.error({file, lineOf(text, error.byte), ""}, std::string("not valid JSON: ") + error.what());
    return Result<ordered_json>::failure(diagnostics);
  }
}

}  // namespace

std::string formatRunSummary(const RunSummary& summary) {
  ordered_json json;
  json["seed"] = summary.seed;
  json["generations"] = summary.generations;
  json["evaluations"] = summary.evaluations;
  json["best_fitness"] = summary.best_fitness;
  json["best_genome"] = summary.best_genome;
  json["best_terms"] = termsObject(summary.term_names, summary.best_terms);
  json["final_error_percent"] = optionalNumber(summary.final_error_percent);
  json["blew_up"] = summary.blew_up;
  json["wall_seconds"] = summary.wall_seconds;
  json["evaluations_per_second"] = summary.evaluations_per_second;
  json["threads"] = summary.threads;
  json["interrupted"] = summary.interrupted;
  return json.dump(2) + "\n";
}

Result<RunSummary> parseRunSummary(std::string_view text, const std::string& file) {
  auto document = parseObject(text, file);
  if (!document) return Result<RunSummary>::failure(document.diagnostics());
  const ordered_json& json = document.value();
  Diagnostics diagnostics;
  MemberReader reader(json, file, diagnostics);
  RunSummary summary;
  reader.number("seed", summary.seed);
  reader.number("generations", summary.generations);
  reader.number("evaluations", summary.evaluations);
  reader.number("best_fitness", summary.best_fitness);
  reader.numbers("best_genome", summary.best_genome);
  if (const ordered_json* terms = reader.find("best_terms")) {
    if (!terms->is_object()) diagnostics.error({file, 0, "/best_terms"}, "must be an object of numbers");
    else
      for (const auto& [name, value] : terms->items()) {
        if (!value.is_number()) {
          diagnostics.error({file, 0, "/best_terms/" + name}, "must be a number");
          continue;
        }
        summary.term_names.push_back(name);
        summary.best_terms.push_back(value.get<double>());
      }
  }
  if (const ordered_json* error = reader.find("final_error_percent")) {
    if (error->is_number()) summary.final_error_percent = error->get<double>();
    else if (!error->is_null()) diagnostics.error({file, 0, "/final_error_percent"}, "must be a number or null");
  }
  reader.boolean("blew_up", summary.blew_up);
  reader.number("wall_seconds", summary.wall_seconds);
  reader.number("evaluations_per_second", summary.evaluations_per_second);
  reader.number("threads", summary.threads);
  reader.boolean("interrupted", summary.interrupted);
  if (diagnostics.hasErrors()) return Result<RunSummary>::failure(diagnostics);
  return Result<RunSummary>(std::move(summary));
}

Diagnostics writeRunSummary(const std::filesystem::path& path, const RunSummary& summary) {
  return writeFileAtomically(path, formatRunSummary(summary));
}

Result<RunSummary> readRunSummary(const std::filesystem::path& path) {
  auto text = readTextFile(path);
  if (!text) return Result<RunSummary>::failure(text.diagnostics());
  return parseRunSummary(text.value(), path.string());
}

std::string formatGenomeFile(std::span<const double> genome) {
  ordered_json json;
  json["genome"] = std::vector<double>(genome.begin(), genome.end());
  return json.dump(2) + "\n";
}

Result<std::vector<double>> parseGenomeFile(std::string_view text, const std::string& file) {
  auto document = parseObject(text, file);
  if (!document) return Result<std::vector<double>>::failure(document.diagnostics());
  Diagnostics diagnostics;
  std::vector<double> genome;
  MemberReader(document.value(), file, diagnostics).numbers("genome", genome);
  for (std::size_t i = 0; i < genome.size(); ++i)
    if (!(genome[i] >= 0.0 && genome[i] <= 1.0))
      diagnostics.error({file, lineOf(text, text.find("genome")), "/genome/" + std::to_string(i)},
                        "gene must be in [0, 1]");
  if (diagnostics.hasErrors()) return Result<std::vector<double>>::failure(diagnostics);
  return Result<std::vector<double>>(std::move(genome));
}

Diagnostics writeGenomeFile(const std::filesystem::path& path, std::span<const double> genome) {
  return writeFileAtomically(path, formatGenomeFile(genome));
}

Result<std::vector<double>> readGenomeFile(const std::filesystem::path& path) {
  auto text = readTextFile(path);
  if (!text) return Result<std::vector<double>>::failure(text.diagnostics());
  return parseGenomeFile(text.value(), path.string());
}

std::string formatEvaluationReport(const EvaluationReport& report) {
  ordered_json json;
  json["fitness"] = report.fitness;
  json["terms"] = termsObject(report.term_names, report.terms);
  json["final_error_percent"] = optionalNumber(report.final_error_percent);
  json["blew_up"] = report.blew_up;
  if (report.matches_summary) json["matches_summary"] = *report.matches_summary;
  return json.dump(2) + "\n";
}

}  // namespace gac::io
