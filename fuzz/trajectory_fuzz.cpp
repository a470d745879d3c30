// A trajectory file (`gac simulate --trajectory`, `gac replay`).

#include "core/io/trajectory_file.hpp"
#include "fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)gac::io::parseTrajectory(gac::fuzz::asText(data, size), "fuzz.trajectory.json");
  return 0;
}
