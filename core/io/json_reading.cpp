#include "core/io/json_reading.hpp"

#include <cmath>
#include <cstdint>
#include <limits>

#include "core/util/number_format.hpp"

namespace gac::io {

JsonDocumentReader::JsonDocumentReader(std::string_view text, std::string file) : file_(std::move(file)) {
  try {
    root_ = Json::parse(text.begin(), text.end());
  } catch (const Json::parse_error& e) {
    diagnostics_.error({file_, lineOfOffset(text, e.byte == 0 ? 0 : e.byte - 1), ""},
                       std::string("not valid JSON: ") + e.what());
    return;
  } catch (const nlohmann::json::exception& e) {  // out_of_range: a number too large for a double
    diagnostics_.error({file_, lineOfFirstOverflowingNumber(text), ""}, std::string("not valid JSON: ") + e.what());
    return;
  }
  locations_ = locateJsonValues(text);
  parsed_ = true;
  if (!root_.is_object()) {
    error("", "must be a JSON object");
    parsed_ = false;
  }
}

void JsonDocumentReader::error(const std::string& pointer, const std::string& message) {
  diagnostics_.error({file_, locations_.lineOf(pointer), pointer.empty() ? "/" : pointer}, message);
}

const Json* JsonDocumentReader::member(const Json& object, const std::string& pointer,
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

bool JsonDocumentReader::number(const Json& value, const std::string& pointer, double& out) {
  if (!value.is_number() || !std::isfinite(value.get<double>())) {
    error(pointer, "must be a finite number");
    return false;
  }
  out = value.get<double>();
  return true;
}

bool JsonDocumentReader::string(const Json& value, const std::string& pointer, std::string& out) {
  if (!value.is_string()) {
    error(pointer, "must be a string");
    return false;
  }
  out = value.get<std::string>();
  return true;
}

bool JsonDocumentReader::numberMember(const Json& object, const std::string& pointer, const char* key,
                                      double& out) {
  const Json* value = member(object, pointer, key);
  return value && number(*value, pointer + "/" + key, out);
}

bool JsonDocumentReader::numberOrSpecial(const Json& value, const std::string& pointer, double& out) {
  if (value.is_number()) {
    out = value.get<double>();
    return true;
  }
  const std::string text = value.is_string() ? value.get<std::string>() : std::string();
  if (text == "inf") out = std::numeric_limits<double>::infinity();
  else if (text == "-inf") out = -std::numeric_limits<double>::infinity();
  else if (text == "nan") out = std::numeric_limits<double>::quiet_NaN();
  else {
    error(pointer, "must be a number, \"inf\", \"-inf\" or \"nan\"");
    return false;
  }
  return true;
}

bool JsonDocumentReader::numberList(const Json& value, const std::string& pointer, std::vector<double>& out,
                                    bool special) {
  if (!value.is_array()) {
    error(pointer, "must be a list of numbers");
    return false;
  }
  out.resize(value.size());
  bool ok = true;
  for (std::size_t i = 0; i < value.size(); ++i) {
    const std::string at = pointer + "/" + std::to_string(i);
    ok = (special ? numberOrSpecial(value[i], at, out[i]) : number(value[i], at, out[i])) && ok;
  }
  return ok;
}

bool JsonDocumentReader::boolean(const Json& value, const std::string& pointer, bool& out) {
  if (!value.is_boolean()) {
    error(pointer, "must be true or false");
    return false;
  }
  out = value.get<bool>();
  return true;
}

bool JsonDocumentReader::checkFormat(const std::string& format, int version) {
  int found = 0;
  return checkFormat(format, version, version, found);
}

bool JsonDocumentReader::checkFormat(const std::string& format, int oldest, int newest, int& found) {
  const Json* name = member(root_, "", "format");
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
    error("/format_version",
          "version " + formatNumber(version) + " is not supported (this build reads " + readable + ")");
    return false;
  }
  found = static_cast<int>(version);
  return true;
}

}  // namespace gac::io
