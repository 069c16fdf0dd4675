#pragma once
/// The seed rules, stated once for experiments, datasets and the CLI. Every
/// seed is derived with deriveSeed, so none depends on the order in which work
/// runs or on the number of threads, and one map seed names one map and one
/// start everywhere.

#include <cstdint>

namespace scout {

/// Seed of generated map `index` of size width x height from `base_seed`:
/// deriveSeed(deriveSeed(base_seed, 65536 W + H), index).
std::uint64_t generatedMapSeed(std::uint64_t base_seed, int width, int height, int index);
/// Seed of map file `index` of a list or folder: deriveSeed(base_seed, index).
std::uint64_t fileMapSeed(std::uint64_t base_seed, int index);
/// Seed of episode `episode` on the map with seed `map_seed` (the same for
/// every planner, so comparisons are paired).
std::uint64_t episodeSeed(std::uint64_t map_seed, int episode);
/// The seed drawStartCell draws from, for a map (or episode) with seed `seed`.
std::uint64_t startCellSeed(std::uint64_t seed);

/// The rules in words, as dataset folders record them (never reworded: a
/// folder is resumed only when they match).
struct SeedRuleText {
  const char* map_seed;
  const char* start_cell;
  const char* episode_seed;
  const char* file_map_seed;  ///< map file j of a list or folder
};
SeedRuleText seedRuleText() noexcept;

}  // namespace scout
