#include "core/util/diagnostics.hpp"

#include <algorithm>

namespace gac {

std::string unknownName(std::string_view what, std::string_view name, std::string_view names) {
  return "unknown " + std::string(what) + " \"" + std::string(name) + "\" (expected one of: " + std::string(names) +
         ")";
}

std::string Diagnostic::toString() const {
  std::string text = where.file.empty() ? std::string("<input>") : where.file;
  text += ":" + std::to_string(where.line) + ": ";
  if (!where.element.empty()) text += where.element + ": ";
  if (severity == Severity::Warning) text += "warning: ";
  return text + message;
}

void Diagnostics::error(SourceRef where, std::string message) {
  items_.push_back({Severity::Error, std::move(where), std::move(message)});
}

void Diagnostics::warning(SourceRef where, std::string message) {
  items_.push_back({Severity::Warning, std::move(where), std::move(message)});
}

void Diagnostics::append(const Diagnostics& other) {
  items_.insert(items_.end(), other.items_.begin(), other.items_.end());
}

bool Diagnostics::hasErrors() const { return errorCount() > 0; }

std::size_t Diagnostics::errorCount() const {
  return static_cast<std::size_t>(std::count_if(items_.begin(), items_.end(), [](const Diagnostic& d) {
    return d.severity == Severity::Error;
  }));
}

std::string Diagnostics::toString() const {
  std::string text;
  for (const auto& item : items_) text += item.toString() + "\n";
  return text;
}

}  // namespace gac
