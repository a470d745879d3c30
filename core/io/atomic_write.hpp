#pragma once
// Writing a file so that readers see either the old contents or the new, never a part.

#include <filesystem>
#include <string_view>

#include "core/util/diagnostics.hpp"

namespace gac::io {

/// Writes `contents` to a temporary file beside `path`, flushes it to disk and renames it
/// over `path`; on failure `path` is untouched and the problem is reported.
Diagnostics writeFileAtomically(const std::filesystem::path& path, std::string_view contents);

/// The whole of a file as text, or an error naming the file.
Result<std::string> readTextFile(const std::filesystem::path& path);

}  // namespace gac::io
