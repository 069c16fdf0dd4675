#include "scout/io/dungeon_map.hpp"

#include <algorithm>
#include <cmath>

#include "channel_sums.hpp"

namespace scout::io {

std::uint8_t dungeonGrey(std::uint8_t r, std::uint8_t g, std::uint8_t b) noexcept {
  // scikit-image works on [0, 1] and ARiADNE scales back by 255; the weights
  // sum to 1, so the level is the weighted sum itself.
  const double luma = 0.2125 * r + 0.7154 * g + 0.0721 * b;
  return static_cast<std::uint8_t>(std::floor(luma + 1e-9));
}

DungeonMap dungeonMapOf(const PngPixels& pixels) {
  DungeonMap map{Grid<CellState>(pixels.width, pixels.height), {}, std::nullopt};
  const auto channels = static_cast<std::size_t>(pixels.channels);
  for (int y = 0; y < pixels.height; ++y) {
    for (int x = 0; x < pixels.width; ++x) {
      const std::size_t i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(pixels.width) +
                             static_cast<std::size_t>(x)) *
                            channels;
      const int grey = channels == 1
                           ? pixels.data[i]
                           : dungeonGrey(pixels.data[i], pixels.data[i + 1], pixels.data[i + 2]);
      map.cells(Cell{x, y}) = grey > kDungeonFreeAbove ? CellState::Free : CellState::Occupied;
      if (grey == kDungeonMarkerGrey) map.marker.push_back(Cell{x, y});
    }
  }
  if (!map.marker.empty()) {
    map.start = map.marker[std::min(kDungeonStartIndex, map.marker.size() - 1)];
  }
  return map;
}

DungeonMap readDungeonMap(const std::filesystem::path& path) {
  return dungeonMapOf(detail::readImagePixels(path));
}

}  // namespace scout::io
