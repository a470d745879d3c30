#pragma once
// Writing a file so that readers see either the old contents or the new, never a part; reading
// one back.

#include <filesystem>
#include <string>
#include <string_view>

#include "core/util/diagnostics.hpp"

namespace gac::io {

/// Writes `contents` to a temporary file beside `path`, flushes it to disk and renames it
/// over `path`; on failure `path` is untouched and the problem is reported.
Diagnostics writeFileAtomically(const std::filesystem::path& path, std::string_view contents);

/// The whole of a file as text, or an error naming the file.
Result<std::string> readTextFile(const std::filesystem::path& path);

/// The file at `path` read and parsed by parse(text, file name), or readTextFile's error.
template <typename T>
Result<T> readParsedFile(const std::filesystem::path& path, Result<T> (*parse)(std::string_view, const std::string&)) {
  auto text = readTextFile(path);
  if (!text) return Result<T>::failure(text.diagnostics());
  return parse(text.value(), path.string());
}

}  // namespace gac::io
