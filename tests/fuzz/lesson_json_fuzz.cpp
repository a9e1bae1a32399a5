// libFuzzer target: see tests/fuzz/fuzz_entries.hpp and README "Development".
#include "tests/fuzz/fuzz_entries.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  smarm::fuzz::lesson_json(data, size);
  return 0;
}
