// A generation file (gac-generation, GA and CMA-ES).

#include "core/io/generation_file.hpp"
#include "fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)gac::io::parseGenerationFile(gac::fuzz::asText(data, size), "fuzz.dna.json");
  return 0;
}
