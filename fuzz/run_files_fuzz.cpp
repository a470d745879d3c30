// A run's genome file (best.genome.json, `gac simulate --genome`) and its summary.json: the
// same bytes go to both readers.

#include "core/io/run_files.hpp"
#include "fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = gac::fuzz::asText(data, size);
  (void)gac::io::parseGenomeFile(text, "fuzz.genome.json");
  (void)gac::io::parseRunSummary(text, "fuzz.summary.json");
  return 0;
}
