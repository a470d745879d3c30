#include "editor/files/atomic_write.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace gac::editor {

std::string temporaryPathFor(const std::string& path) {
  return path + ".tmp" + std::to_string(static_cast<long>(::getpid()));
}

bool replaceFile(const std::string& from, const std::string& to, std::string& error) {
  std::error_code code;
  std::filesystem::rename(from, to, code);
  if (!code) return true;
  error = "cannot write " + to + ": " + code.message();
  std::filesystem::remove(from, code);
  return false;
}

bool writeFileAtomically(const std::string& path, const std::string& content, std::string& error) {
  std::string temporary = temporaryPathFor(path);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) {
      error = "cannot write " + path + ": " + std::strerror(errno);
      return false;
    }
    out << content;
    out.flush();
    if (!out) {
      error = "cannot write " + path + ": write failed";
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      return false;
    }
  }
  return replaceFile(temporary, path, error);
}

}  // namespace gac::editor
