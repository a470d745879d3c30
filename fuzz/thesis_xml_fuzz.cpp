// The thesis triple: the input holds Structure.xml, Phenotype.xml and Application_inputs.xml
// separated by lines of "=====" (a missing part is a missing file); they are written to a
// folder of this process and loaded as `gac validate` loads a thesis folder, then compiled
// when valid.

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/io/project_files.hpp"
#include "core/sim/compile.hpp"
#include "fuzz/fuzz_input.hpp"

namespace {

namespace fs = std::filesystem;

const fs::path& folder() {
  static const fs::path path = [] {
    std::string pattern = (fs::temp_directory_path() / "gac-fuzz-thesis-XXXXXX").string();
    if (!mkdtemp(pattern.data())) std::abort();
    return fs::path(pattern);
  }();
  return path;
}

void writeOrRemove(const fs::path& path, bool present, std::string_view text) {
  if (!present) {
    fs::remove(path);
    return;
  }
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(text.data(), static_cast<std::streamsize>(text.size()));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view rest = gac::fuzz::asText(data, size);
  const char* names[] = {"Structure.xml", "Phenotype.xml", "Application_inputs.xml"};
  constexpr std::string_view kSeparator = "\n=====\n";
  for (const char* name : names) {
    const std::size_t end = rest.find(kSeparator);
    const bool present = !rest.empty() || end != std::string_view::npos;
    writeOrRemove(folder() / name, present, rest.substr(0, end));
    rest = end == std::string_view::npos ? std::string_view{} : rest.substr(end + kSeparator.size());
  }
  const auto project = gac::io::loadThesisFolder(folder());
  if (project && !gac::sim::compile(project.value())) __builtin_trap();  // validation accepted what compile refuses
  return 0;
}
