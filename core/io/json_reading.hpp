#pragma once
// Typed reading of a parsed JSON document for the files GAC writes itself (trajectories,
// environment states, generation files, run summaries, genomes), with every problem
// reported at its file, line and JSON pointer (private to core/io). The project file has
// its own lenient reader (defaults, unknown-key warnings) in project_json_reader.cpp on
// the same line lookup (JsonLocations::lineOf).

#include <array>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/io/json_locations.hpp"
#include "core/util/diagnostics.hpp"

namespace gac::io {

/// Objects keep their key order (a run summary's terms are listed in order).
using Json = nlohmann::ordered_json;

/// A parsed document plus where each of its values sits in the text.
class JsonDocumentReader {
 public:
  /// Parses `text`; on a syntax error ok() is false and the problem is in diagnostics().
  JsonDocumentReader(std::string_view text, std::string file);

  bool ok() const { return parsed_; }
  const Json& root() const { return root_; }
  Diagnostics& diagnostics() { return diagnostics_; }

  /// Reports a problem at JSON pointer `pointer`.
  void error(const std::string& pointer, const std::string& message);
  /// The member `key` of the object at `pointer`, or null (with an error) if missing.
  const Json* member(const Json& object, const std::string& pointer, const char* key);
  /// A finite number at `pointer`.
  bool number(const Json& value, const std::string& pointer, double& out);
  /// A string at `pointer`.
  bool string(const Json& value, const std::string& pointer, std::string& out);
  /// A list of N finite numbers at `pointer`.
  template <std::size_t N>
  bool numbers(const Json& value, const std::string& pointer, std::array<double, N>& out) {
    if (!value.is_array() || value.size() != N) {
      error(pointer, "must be a list of " + std::to_string(N) + " numbers");
      return false;
    }
    bool ok = true;
    for (std::size_t i = 0; i < N; ++i) ok = number(value[i], pointer + "/" + std::to_string(i), out[i]) && ok;
    return ok;
  }
  /// The number member `key` of `object`.
  bool numberMember(const Json& object, const std::string& pointer, const char* key, double& out);
  /// A number, or one of the strings "inf", "-inf" and "nan" that JSON numbers cannot hold.
  bool numberOrSpecial(const Json& value, const std::string& pointer, double& out);
  /// A list of numbers at `pointer`; `special` also takes "inf", "-inf" and "nan".
  bool numberList(const Json& value, const std::string& pointer, std::vector<double>& out, bool special = false);
  /// true or false at `pointer`.
  bool boolean(const Json& value, const std::string& pointer, bool& out);
  /// An integer (a JSON number with no fraction, within Integer's range) at `pointer`.
  template <typename Integer>
  bool integer(const Json& value, const std::string& pointer, Integer& out) {
    if (!value.is_number_integer()) {
      error(pointer, "must be a whole number");
      return false;
    }
    if (std::is_unsigned_v<Integer> && !value.is_number_unsigned()) {
      error(pointer, "must not be negative");
      return false;
    }
    const bool fits = value.is_number_unsigned()
                          ? value.get<std::uint64_t>() <= static_cast<std::uint64_t>(std::numeric_limits<Integer>::max())
                          : value.get<std::int64_t>() >= static_cast<std::int64_t>(std::numeric_limits<Integer>::min()) &&
                                value.get<std::int64_t>() <= static_cast<std::int64_t>(std::numeric_limits<Integer>::max());
    if (!fits) {
      error(pointer, "is out of range");
      return false;
    }
    out = value.get<Integer>();
    return true;
  }
  /// The integer member `key` of `object`.
  template <typename Integer>
  bool integerMember(const Json& object, const std::string& pointer, const char* key, Integer& out) {
    const Json* value = member(object, pointer, key);
    return value && integer(*value, pointer + "/" + key, out);
  }
  /// Checks "format" and "format_version" members.
  bool checkFormat(const std::string& format, int version);
  /// Checks "format" and that "format_version" is one of oldest..newest; stores it in `found`.
  bool checkFormat(const std::string& format, int oldest, int newest, int& found);

 private:
  std::string file_;
  Json root_;
  JsonLocations locations_;
  Diagnostics diagnostics_;
  bool parsed_ = false;
};

}  // namespace gac::io
