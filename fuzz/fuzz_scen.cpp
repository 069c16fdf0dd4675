// libFuzzer target: Moving AI .scen scenario files (fuzz/README.md).
#define SCOUT_FUZZ_SEARCH
#include "fuzz_support.hpp"
#include "readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return scout::fuzz::runOne(data, size, "input.scen", scout::fuzz::readScenarios);
}
