#pragma once
// Where each value of a JSON text sits: nlohmann-json gives no positions for values, so
// this scanner walks the text once and maps every JSON pointer to its 1-based line.

#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace gac::io {

struct JsonLocations {
  std::map<std::string, int> lines;         // JSON pointer ("" = root) -> line its value starts on
  std::vector<std::string> duplicate_keys;  // pointers of keys that appear twice in one object
  bool too_deep = false;                    // nesting passed the limit; scanning stopped there

  /// The line of the value at `pointer`, else of its nearest located ancestor; 0 if none.
  int lineOf(const std::string& pointer) const;
};

/// Lines of every value in `text`, which must already have parsed as JSON; stops (and sets
/// too_deep) where objects and arrays nest deeper than `max_depth`.
JsonLocations locateJsonValues(std::string_view text, std::size_t max_depth = 64);

/// The 1-based line holding byte `offset` of `text`.
int lineOfOffset(std::string_view text, std::size_t offset);

/// The 1-based line of the first number in `text` too large for a double (e.g. 1e999), or 0:
/// nlohmann refuses such a number with an out_of_range exception that has no position.
int lineOfFirstOverflowingNumber(std::string_view text);

}  // namespace gac::io
