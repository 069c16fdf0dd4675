// libFuzzer target: PGM images (P2, P5) through readGreyImage and readMap (fuzz/README.md).
#define SCOUT_FUZZ_IO
#include "fuzz_support.hpp"
#include "readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return scout::fuzz::runOne(data, size, "input.pgm", scout::fuzz::readImage);
}
