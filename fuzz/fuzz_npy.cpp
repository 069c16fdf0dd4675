// libFuzzer target: NumPy .npy arrays (readNpy) (fuzz/README.md).
#define SCOUT_FUZZ_LEARN_CORE
#include "fuzz_support.hpp"
#include "readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return scout::fuzz::runOne(data, size, "input.npy", scout::fuzz::readNpy);
}
