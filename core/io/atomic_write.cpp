#include "core/io/atomic_write.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace gac::io {

namespace {

std::string systemError() { return std::strerror(errno); }

/// Writes all of `contents` to `fd`, retrying short writes.
bool writeAll(int fd, std::string_view contents) {
  while (!contents.empty()) {
    const ssize_t written = ::write(fd, contents.data(), contents.size());
    if (written < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    contents.remove_prefix(static_cast<std::size_t>(written));
  }
  return true;
}

}  // namespace

Diagnostics writeFileAtomically(const std::filesystem::path& path, std::string_view contents) {
  Diagnostics diagnostics;
  const SourceRef where{path.string(), 0, ""};
  // mkstemp picks a fresh name in the target's directory, so the rename stays on one file system.
  std::string temp_name = path.string() + ".tmp-XXXXXX";
  const int fd = ::mkstemp(temp_name.data());
  if (fd < 0) {
    diagnostics.error(where, "cannot create a temporary file beside it: " + systemError());
    return diagnostics;
  }
  const bool written = writeAll(fd, contents) && ::fsync(fd) == 0;
  const std::string write_error = written ? std::string() : systemError();
  // mkstemp creates 0600; project files are meant to be shared, so owner rw, others r.
  ::fchmod(fd, 0644);
  if (::close(fd) != 0 || !written) {
    diagnostics.error(where, "cannot write: " + (written ? systemError() : write_error));
    ::unlink(temp_name.c_str());
    return diagnostics;
  }
  if (::rename(temp_name.c_str(), path.c_str()) != 0) {
    diagnostics.error(where, "cannot replace the file: " + systemError());
    ::unlink(temp_name.c_str());
  }
  return diagnostics;
}

Result<std::string> readTextFile(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    Diagnostics diagnostics;
    diagnostics.error({path.string(), 0, ""}, "is a folder, not a file");
    return Result<std::string>::failure(diagnostics);
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    Diagnostics diagnostics;
    diagnostics.error({path.string(), 0, ""}, "cannot open the file: " + systemError());
    return Result<std::string>::failure(diagnostics);
  }
  std::ostringstream contents;
  contents << in.rdbuf();
  return std::string(contents.str());
}

}  // namespace gac::io
