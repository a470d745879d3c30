// An editor script (gac-editor --script, tests/gui/).

#include "editor/script/script.hpp"
#include "fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)gac::editor::parseScript(gac::fuzz::asText(data, size), "fuzz.script");
  return 0;
}
