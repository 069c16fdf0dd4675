// libFuzzer target: H3 model cards (NAME.card.json, readModelCard) (fuzz/README.md).
#define SCOUT_FUZZ_LEARN
#include "fuzz_support.hpp"
#include "readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return scout::fuzz::runOne(data, size, "input.card.json", scout::fuzz::readModelCard);
}
