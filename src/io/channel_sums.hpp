#pragma once
/// Private: images as exact channel sums, for readers that must threshold the
/// true average of a colour pixel (map_server does), not a rounded grey level.
/// Defined in grey_image.cpp.

#include <cstdint>
#include <filesystem>

#include "scout/grid/grid.hpp"
#include "scout/io/png_codec.hpp"

namespace scout::io::detail {

/// Pixel i averages to sums[i] / channels, each channel 0..255.
struct ChannelSums {
  Grid<std::uint16_t> sums;
  int channels = 1;  ///< 1 (grey) or 3 (colour; alpha is never summed)
};

/// Reads a PNG or PGM (format from the extension, else the first bytes) as
/// 8-bit grey (channels 1) or RGB (channels 3) pixels, alpha dropped.
[[nodiscard]] PngPixels readImagePixels(const std::filesystem::path& path);

/// Reads an image as readGreyImage does, before the rounding to 8 bits.
[[nodiscard]] ChannelSums readChannelSums(const std::filesystem::path& path);

}  // namespace scout::io::detail
