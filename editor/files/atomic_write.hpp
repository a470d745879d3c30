#pragma once
// Writing files so that a crash never leaves half a file: temp file, then rename.

#include <string>

namespace gac::editor {

/// Writes `content` to `path` atomically; false with `error` filled on failure.
bool writeFileAtomically(const std::string& path, const std::string& content, std::string& error);
/// A temporary path next to `path` (same directory, so rename is atomic).
std::string temporaryPathFor(const std::string& path);
/// Renames `from` to `to` (replacing it); false with `error` filled on failure.
bool replaceFile(const std::string& from, const std::string& to, std::string& error);

}  // namespace gac::editor
