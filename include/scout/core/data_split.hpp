#pragma once
/// The split of a folder of map files into training, development and
/// evaluation files (the research protocol's three disjoint ranges, for maps
/// that come as files: DungeonMaps' training folder). A file's part follows
/// from its name alone, so the split is the same on every machine, in every
/// listing order, and when files are added to or removed from the folder.

#include <cstdint>
#include <string>
#include <string_view>

namespace scout {

enum class FileSplit : std::uint8_t {
  All,          ///< no split: every file
  Training,     ///< 7 of 10 files: what models train on
  Development,  ///< 2 of 10: where every choice is made
  Evaluation,   ///< 1 of 10: held back for the final table, run once
};

/// "all", "train", "dev", "eval".
const char* toString(FileSplit split) noexcept;
/// The inverse of toString; throws ParameterError naming `parameter` otherwise.
FileSplit parseFileSplit(const std::string& text, const std::string& parameter = "split");

/// The part a file belongs to, by its name without the folder: h = FNV-1a 64
/// of the name's bytes, then h mod 10 in 0..6 Training, 7..8 Development, 9
/// Evaluation. Never All.
FileSplit fileSplitOf(std::string_view file_name) noexcept;

/// Whether a file of that name is in `split` (All holds every file).
bool inFileSplit(std::string_view file_name, FileSplit split) noexcept;

/// 64-bit FNV-1a of bytes (fingerprints, file hashes, shards and the split;
/// not for security).
std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t hash = 0xcbf29ce484222325ULL);

}  // namespace scout
