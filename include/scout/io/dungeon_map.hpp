#pragma once
/// DungeonMaps: the training and test maps of the learned-exploration
/// literature (Chen et al.'s DRL_robot_exploration, ARiADNE and its
/// successors), read as those projects read them.
///
/// The image is read as grey with luma weights, as scikit-image's rgb2gray
/// does, and truncated to an integer as ARiADNE's `(imread(f, 1) * 255)
/// .astype(int)`: grey = floor(0.2125 R + 0.7154 G + 0.0721 B), and a grey
/// image's level as it is. A pixel of grey > 150 is free, any other occupied.
/// The pixels of grey exactly 208 mark the robot's start (a 16 x 16 block in
/// the published maps; the marker is itself free), and the start is the 128th
/// of them in row-major order (ARiADNE's `nonzero(map == 208)[:, 127]`), or
/// the last one when fewer than 128 are marked.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

#include "scout/grid/grid.hpp"
#include "scout/io/png_codec.hpp"

namespace scout::io {

inline constexpr int kDungeonFreeAbove = 150;           ///< grey > this is free
inline constexpr int kDungeonMarkerGrey = 208;          ///< the start marker's grey
inline constexpr std::size_t kDungeonStartIndex = 127;  ///< ARiADNE's marker pixel

/// An image read by the DungeonMaps rule.
struct DungeonMap {
  Grid<CellState> cells;      ///< Free and Occupied only
  std::vector<Cell> marker;   ///< the marker's pixels, row-major
  std::optional<Cell> start;  ///< the start the marker gives; nullopt without a marker
};

/// The grey level of an 8-bit RGB pixel by the rule above. The 1e-9 keeps a
/// grey pixel (R = G = B) at its own level despite the weights' rounding.
[[nodiscard]] std::uint8_t dungeonGrey(std::uint8_t r, std::uint8_t g, std::uint8_t b) noexcept;

/// Decoded pixels (grey or RGB) by the DungeonMaps rule.
DungeonMap dungeonMapOf(const PngPixels& pixels);
/// Reads a PNG or PGM by the DungeonMaps rule. Throws ParseError as
/// readGreyImage does for a missing or malformed file.
DungeonMap readDungeonMap(const std::filesystem::path& path);

}  // namespace scout::io
