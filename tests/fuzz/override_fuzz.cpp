// libFuzzer target: see tests/fuzz/fuzz_entries.hpp and README "Development".
#include "tests/fuzz/fuzz_entries.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  smarm::fuzz::overrides(data, size);
  return 0;
}
