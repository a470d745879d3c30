#pragma once
// Typed reading of a parsed JSON document for the simulation's files, with every problem
// reported at its file, line and JSON pointer (private to core/io).

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/io/json_locations.hpp"
#include "core/util/diagnostics.hpp"

namespace gac::io {

/// A parsed document plus where each of its values sits in the text.
class JsonDocumentReader {
 public:
  /// Parses `text`; on a syntax error ok() is false and the problem is in diagnostics().
  JsonDocumentReader(std::string_view text, std::string file);

  bool ok() const { return parsed_; }
  const nlohmann::json& root() const { return root_; }
  Diagnostics& diagnostics() { return diagnostics_; }

  /// Reports a problem at JSON pointer `pointer`.
  void error(const std::string& pointer, const std::string& message);
  /// The member `key` of the object at `pointer`, or null (with an error) if missing.
  const nlohmann::json* member(const nlohmann::json& object, const std::string& pointer, const char* key);
  /// A finite number at `pointer`.
  bool number(const nlohmann::json& value, const std::string& pointer, double& out);
  /// A string at `pointer`.
  bool string(const nlohmann::json& value, const std::string& pointer, std::string& out);
  /// A list of N finite numbers at `pointer`.
  template <std::size_t N>
  bool numbers(const nlohmann::json& value, const std::string& pointer, std::array<double, N>& out) {
    if (!value.is_array() || value.size() != N) {
      error(pointer, "must be a list of " + std::to_string(N) + " numbers");
      return false;
    }
    bool ok = true;
    for (std::size_t i = 0; i < N; ++i) ok = number(value[i], pointer + "/" + std::to_string(i), out[i]) && ok;
    return ok;
  }
  /// The number member `key` of `object`.
  bool numberMember(const nlohmann::json& object, const std::string& pointer, const char* key, double& out);
  /// An integer (a JSON number with no fraction, within int's range) at `pointer`.
  bool integer(const nlohmann::json& value, const std::string& pointer, int& out);
  /// The integer member `key` of `object`.
  bool integerMember(const nlohmann::json& object, const std::string& pointer, const char* key, int& out);
  /// Checks "format" and "format_version" members.
  bool checkFormat(const std::string& format, int version);
  /// Checks "format" and that "format_version" is one of oldest..newest; stores it in `found`.
  bool checkFormat(const std::string& format, int oldest, int newest, int& found);

 private:
  int lineOf(const std::string& pointer) const;
  std::string file_;
  nlohmann::json root_;
  JsonLocations locations_;
  Diagnostics diagnostics_;
  bool parsed_ = false;
};

}  // namespace gac::io
