// libFuzzer target: results databases (SQLite) opened for report and merge (fuzz/README.md).
#define SCOUT_FUZZ_EXPERIMENT
#include "fuzz_support.hpp"
#include "readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return scout::fuzz::runOne(data, size, "input.sqlite", scout::fuzz::readResultsDb);
}
