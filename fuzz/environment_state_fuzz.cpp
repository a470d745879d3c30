// An environment state file (`gac simulate --save-state`, Load_environment).

#include "core/io/environment_state_file.hpp"
#include "fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)gac::io::parseEnvironmentState(gac::fuzz::asText(data, size), "fuzz.state.json");
  return 0;
}
