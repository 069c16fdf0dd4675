#include "scout/core/seed_rules.hpp"

#include "scout/core/random.hpp"

namespace scout {

namespace {

// The salts: changing one changes every map, start or episode scout has made.
constexpr std::uint64_t kMapSizeFactor = 65536;     // size salt 65536 W + H
constexpr std::uint64_t kStartCellSalt = 0x5747;    // "WG"
constexpr std::uint64_t kEpisodeSalt = 0x45504953;  // "EPIS"

}  // namespace

std::uint64_t generatedMapSeed(std::uint64_t base_seed, int width, int height, int index) {
  const std::uint64_t size_salt =
      kMapSizeFactor * static_cast<std::uint64_t>(width) + static_cast<std::uint64_t>(height);
  return deriveSeed(deriveSeed(base_seed, size_salt), static_cast<std::uint64_t>(index));
}

std::uint64_t fileMapSeed(std::uint64_t base_seed, int index) {
  return deriveSeed(base_seed, static_cast<std::uint64_t>(index));
}

std::uint64_t episodeSeed(std::uint64_t map_seed, int episode) {
  return deriveSeed(deriveSeed(map_seed, kEpisodeSalt), static_cast<std::uint64_t>(episode));
}

std::uint64_t startCellSeed(std::uint64_t seed) { return deriveSeed(seed, kStartCellSalt); }

SeedRuleText seedRuleText() noexcept {
  return {"map_seed = deriveSeed(deriveSeed(base_seed, 65536 W + H), j)",
          "drawStartCell(map, deriveSeed(map_seed, 0x5747))",
          "deriveSeed(deriveSeed(map_seed, 0x45504953), e)",
          "map_seed = deriveSeed(base_seed, j), j the file's index in the list (a folder sorted by "
          "name)"};
}

}  // namespace scout
