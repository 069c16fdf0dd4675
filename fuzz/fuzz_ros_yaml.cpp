// libFuzzer target: ROS map_server YAML (its image: the fixtures map.pgm, map.png)
// (fuzz/README.md).
#define SCOUT_FUZZ_IO
#include "fuzz_support.hpp"
#include "readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool fixtures = (scout::fuzz::writeFixtures(scout::fuzz::workDir()), true);
  (void)fixtures;
  return scout::fuzz::runOne(data, size, "input.yaml", scout::fuzz::readRosYaml);
}
