#include "core/io/json_reading.hpp"

#include <cmath>
#include <cstdint>
#include <limits>

namespace gac::io {

JsonDocumentReader::JsonDocumentReader(std::string_view text, std::string file) : file_(std::move(file)) {
  try {
    root_ = nlohmann::json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::parse_error& e) {
    diagnostics_.error({file_, lineOfOffset(text, e.byte == 0 ? 0 : e.byte - 1), ""},
                       std::string("not valid JSON: ") + e.what());
    return;
  }
  locations_ = locateJsonValues(text);
  parsed_ = true;
  if (!root_.is_object()) {
    error("", "must be a JSON object");
    parsed_ = false;
  }
}

int JsonDocumentReader::lineOf(const std::string& pointer) const {
  for (std::string probe = pointer;; probe.erase(probe.rfind('/'))) {
    if (auto found = locations_.lines.find(probe); found != locations_.lines.end()) return found->second;
    if (probe.empty()) return 0;
  }
}

void JsonDocumentReader::error(const std::string& pointer, const std::string& message) {
  diagnostics_.error({file_, lineOf(pointer), pointer.empty() ? "/" : pointer}, message);
}

const nlohmann::json* JsonDocumentReader::member(const nlohmann::json& object, const std::string& pointer,
                                                 const char* key) {
  if (!object.is_object()) {
    error(pointer, "must be a JSON object");
    return nullptr;
  }
  const auto found = object.find(key);
  if (found == object.end()) {
    error(pointer, std::string("missing member \"") + key + "\"");
    return nullptr;
  }
  return &*found;
}

bool JsonDocumentReader::number(const nlohmann::json& value, const std::string& pointer, double& out) {
  if (!value.is_number() || !std::isfinite(value.get<double>())) {
    error(pointer, "must be a finite number");
    return false;
  }
  out = value.get<double>();
  return true;
}

bool JsonDocumentReader::string(const nlohmann::json& value, const std::string& pointer, std::string& out) {
  if (!value.is_string()) {
    error(pointer, "must be a string");
    return false;
  }
  out = value.get<std::string>();
  return true;
}

bool JsonDocumentReader::numberMember(const nlohmann::json& object, const std::string& pointer, const char* key,
                                      double& out) {
  const nlohmann::json* value = member(object, pointer, key);
  return value && number(*value, pointer + "/" + key, out);
}

bool JsonDocumentReader::integer(const nlohmann::json& value, const std::string& pointer, int& out) {
  if (!value.is_number_integer() || value.get<std::int64_t>() < std::numeric_limits<int>::min() ||
      value.get<std::int64_t>() > std::numeric_limits<int>::max()) {
    error(pointer, "must be a whole number");
    return false;
  }
  out = static_cast<int>(value.get<std::int64_t>());
  return true;
}

bool JsonDocumentReader::integerMember(const nlohmann::json& object, const std::string& pointer, const char* key,
                                       int& out) {
  const nlohmann::json* value = member(object, pointer, key);
  return value && integer(*value, pointer + "/" + key, out);
}

bool JsonDocumentReader::checkFormat(const std::string& format, int version) {
  int found = 0;
  return checkFormat(format, version, version, found);
}

bool JsonDocumentReader::checkFormat(const std::string& format, int oldest, int newest, int& found) {
  const nlohmann::json* name = member(root_, "", "format");
  if (!name) return false;
  if (!name->is_string() || name->get<std::string>() != format) {
    error("/format", "must be \"" + format + "\" (is this the right kind of file?)");
    return false;
  }
  double version = 0;
  if (!numberMember(root_, "", "format_version", version)) return false;
  if (version != std::floor(version) || version < oldest || version > newest) {
    const std::string readable =
        oldest == newest ? std::to_string(newest) : std::to_string(oldest) + " to " + std::to_string(newest);
    error("/format_version", "version " + std::to_string(static_cast<int>(version)) +
                                 " is not supported (this build reads " + readable + ")");
    return false;
  }
  found = static_cast<int>(version);
  return true;
}

}  // namespace gac::io
