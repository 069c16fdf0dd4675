// libFuzzer target: TOML experiment configs (parseExperimentConfig; the map
// files a config may name: the fixture map.map beside it).
#define SCOUT_FUZZ_IO
#define SCOUT_FUZZ_EXPERIMENT
#include "fuzz_support.hpp"
#include "readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool fixtures = (scout::fuzz::writeFixtures(scout::fuzz::workDir()), true);
  (void)fixtures;
  return scout::fuzz::runOne(data, size, "input.toml", scout::fuzz::readConfig);
}
