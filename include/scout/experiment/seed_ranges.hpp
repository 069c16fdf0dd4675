#pragma once
/// The research protocol's base seeds (configs/seed_ranges.toml, the one list):
/// the training, development and evaluation ranges of every shipped design.
/// Labelling maps from a development, evaluation or retired range is refused
/// (`scout dataset`, the Dask dataset driver): training never touches the maps
/// that choices are made on or that final tables are run on.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace scout::experiment {

enum class SeedRole : std::uint8_t {
  Training,     ///< datasets only
  Development,  ///< every choice is made here
  Evaluation,   ///< final tables, run once
  Retired,      ///< a former evaluation range: still never trained on
};

/// "training", "development", "evaluation", "retired".
const char* toString(SeedRole role) noexcept;

struct SeedRange {
  std::string name;  ///< what uses it
  SeedRole role = SeedRole::Training;
  std::uint64_t first = 0;  ///< base seeds first .. first + count - 1
  std::uint64_t count = 1;
  [[nodiscard]] bool contains(std::uint64_t seed) const noexcept {
    return seed >= first && seed - first < count;
  }
  /// Whether datasets may be labelled from it: training ranges only.
  [[nodiscard]] bool trainable() const noexcept { return role == SeedRole::Training; }
};

/// Reads a seed-range file. Throws ParseError (file, line, key) for a malformed
/// file, an unknown role, or two ranges that overlap.
std::vector<SeedRange> loadSeedRanges(const std::filesystem::path& path);
/// The shipped configs/seed_ranges.toml (core/data_dir.hpp); throws Error
/// when it is not there.
const std::vector<SeedRange>& shippedSeedRanges();

/// Throws ParameterError naming `parameter` when `base_seed` lies in a range
/// that is not for training, with the range and the refused ranges listed.
void refuseUntrainableSeed(std::uint64_t base_seed, const std::vector<SeedRange>& ranges,
                           const std::string& parameter = "base_seed");

}  // namespace scout::experiment
