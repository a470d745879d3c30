#pragma once
// JSON pointers (RFC 6901) name the element a diagnostic is about, in every file format.

#include <string>
#include <string_view>

namespace gac {

/// A name as one JSON-pointer token ("~" -> "~0", "/" -> "~1").
std::string jsonPointerToken(std::string_view name);

}  // namespace gac
