// libFuzzer target: HouseExpo floor plans (.json) (fuzz/README.md).
#define SCOUT_FUZZ_IO
#include "fuzz_support.hpp"
#include "readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return scout::fuzz::runOne(data, size, "input.json", scout::fuzz::readHouseExpo);
}
