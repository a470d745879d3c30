#include "core/io/run_files.hpp"

#include <cmath>

#include <nlohmann/json.hpp>

#include "core/io/atomic_write.hpp"
#include "core/io/json_reading.hpp"
#include "core/util/json_pointer.hpp"

namespace gac::io {

namespace {

using ordered_json = nlohmann::ordered_json;

ordered_json termsObject(const std::vector<std::string>& names, const std::vector<double>& values) {
  ordered_json terms = ordered_json::object();
  for (std::size_t i = 0; i < names.size() && i < values.size(); ++i) terms[names[i]] = values[i];
  return terms;
}

ordered_json optionalNumber(const std::optional<double>& value) {
  return value ? ordered_json(*value) : ordered_json(nullptr);
}

/// Every member of a run file is required but the booleans, which older files lack.
class RunFileReader {
 public:
  explicit RunFileReader(JsonDocumentReader& reader) : reader_(reader) {}
  void number(const char* key, double& out) { reader_.numberMember(reader_.root(), "", key, out); }
  template <typename Integer>
  void integer(const char* key, Integer& out) {
    reader_.integerMember(reader_.root(), "", key, out);
  }
  void numbers(const char* key, std::vector<double>& out) {
    if (const Json* value = reader_.member(reader_.root(), "", key)) reader_.numberList(*value, std::string("/") + key, out);
  }
  void optionalBoolean(const char* key, bool& out) {
    if (const auto found = reader_.root().find(key); found != reader_.root().end())
      reader_.boolean(*found, std::string("/") + key, out);
  }

 private:
  JsonDocumentReader& reader_;
};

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
  JsonDocumentReader document(text, file);
  if (!document.ok()) return Result<RunSummary>::failure(document.diagnostics());
  const Json& json = document.root();
  RunFileReader reader(document);
  RunSummary summary;
  reader.integer("seed", summary.seed);
  reader.integer("generations", summary.generations);
  reader.integer("evaluations", summary.evaluations);
  reader.number("best_fitness", summary.best_fitness);
  reader.numbers("best_genome", summary.best_genome);
  if (const auto terms = json.find("best_terms"); terms != json.end()) {
    if (!terms->is_object()) document.error("/best_terms", "must be an object of numbers");
    else
      for (const auto& [name, value] : terms->items()) {
        double term = 0.0;
        if (!document.number(value, "/best_terms/" + jsonPointerToken(name), term)) continue;
        summary.term_names.push_back(name);
        summary.best_terms.push_back(term);
      }
  }
  if (const auto error = json.find("final_error_percent"); error != json.end() && !error->is_null()) {
    double percent = 0.0;
    if (document.number(*error, "/final_error_percent", percent)) summary.final_error_percent = percent;
  }
  reader.optionalBoolean("blew_up", summary.blew_up);
  reader.number("wall_seconds", summary.wall_seconds);
  reader.number("evaluations_per_second", summary.evaluations_per_second);
  reader.integer("threads", summary.threads);
  reader.optionalBoolean("interrupted", summary.interrupted);
  if (document.diagnostics().hasErrors()) return Result<RunSummary>::failure(document.diagnostics());
  return Result<RunSummary>(std::move(summary));
}

Diagnostics writeRunSummary(const std::filesystem::path& path, const RunSummary& summary) {
  return writeFileAtomically(path, formatRunSummary(summary));
}

Result<RunSummary> readRunSummary(const std::filesystem::path& path) { return readParsedFile(path, parseRunSummary); }

std::string formatGenomeFile(std::span<const double> genome) {
  ordered_json json;
  json["genome"] = std::vector<double>(genome.begin(), genome.end());
  return json.dump(2) + "\n";
}

Result<std::vector<double>> parseGenomeFile(std::string_view text, const std::string& file) {
  JsonDocumentReader document(text, file);
  if (!document.ok()) return Result<std::vector<double>>::failure(document.diagnostics());
  std::vector<double> genome;
  RunFileReader(document).numbers("genome", genome);
  for (std::size_t i = 0; i < genome.size(); ++i)
    if (!(genome[i] >= 0.0 && genome[i] <= 1.0)) document.error("/genome/" + std::to_string(i), "gene must be in [0, 1]");
  if (document.diagnostics().hasErrors()) return Result<std::vector<double>>::failure(document.diagnostics());
  return Result<std::vector<double>>(std::move(genome));
}

Diagnostics writeGenomeFile(const std::filesystem::path& path, std::span<const double> genome) {
  return writeFileAtomically(path, formatGenomeFile(genome));
}

Result<std::vector<double>> readGenomeFile(const std::filesystem::path& path) {
  return readParsedFile(path, parseGenomeFile);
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
