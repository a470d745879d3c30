#include "core/export/run_log.hpp"

#include <map>
#include <sstream>

#include "core/io/atomic_write.hpp"
#include "core/util/number_format.hpp"

namespace gac::exports {

namespace {

std::vector<std::string> splitCells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

}  // namespace

Result<std::vector<RunLogRow>> parseRunLog(std::string_view text, const std::string& file) {
  using LogResult = Result<std::vector<RunLogRow>>;
  Diagnostics diagnostics;
  std::istringstream lines{std::string(text)};
  std::string line;
  int line_number = 0;
  std::map<std::string, std::size_t> columns;
  std::vector<RunLogRow> rows;
  const char* required[] = {"generation", "best", "mean", "worst", "mutation_probability"};
  while (std::getline(lines, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::vector<std::string> cells = splitCells(line);
    if (columns.empty()) {
      for (std::size_t i = 0; i < cells.size(); ++i) columns[cells[i]] = i;
      for (const char* name : required)
        if (!columns.count(name)) diagnostics.error({file, line_number, ""}, std::string("the header has no \"") + name + "\" column");
      if (diagnostics.hasErrors()) return LogResult::failure(diagnostics);
      continue;
    }
    auto value = [&](const char* name) -> std::optional<double> {
      const auto column = columns.find(name);
      if (column == columns.end() || column->second >= cells.size()) return std::nullopt;
      return parseNumber(cells[column->second]);
    };
    RunLogRow row;
    const auto generation = value("generation");
    const auto best = value("best"), mean = value("mean"), worst = value("worst");
    const auto mutation = value("mutation_probability");
    if (!generation || !best || !mean || !worst || !mutation) {
      diagnostics.error({file, line_number, ""}, "not a log line of numbers: " + line);
      continue;
    }
    row.generation = static_cast<int>(*generation);
    row.best = *best;
    row.mean = *mean;
    row.worst = *worst;
    row.mutation_probability = *mutation;
    row.diversity = value("diversity").value_or(0.0);
    rows.push_back(row);
  }
  if (columns.empty()) diagnostics.error({file, 0, ""}, "is empty: no header and no generation");
  else if (rows.empty() && !diagnostics.hasErrors()) diagnostics.error({file, 0, ""}, "holds no generation yet");
  if (diagnostics.hasErrors()) return LogResult::failure(diagnostics);
  return LogResult(std::move(rows), diagnostics);
}

Result<std::vector<RunLogRow>> readRunLog(const std::filesystem::path& path) {
  auto text = io::readTextFile(path);
  if (!text) return Result<std::vector<RunLogRow>>::failure(text.diagnostics());
  return parseRunLog(text.value(), path.string());
}

}  // namespace gac::exports
