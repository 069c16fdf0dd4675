#pragma once
/// PNG encoding and decoding (libpng), shared by the map readers and writers
/// (scout::io) and the pictures (scout::viz). libpng's headers stay inside
/// scout::io.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace scout::io {

/// 8-bit pixels, row-major and packed: grey (channels 1) or RGB (channels 3).
struct PngPixels {
  int width = 0;   ///< [pixels]
  int height = 0;  ///< [pixels]
  int channels = 0;
  std::vector<std::uint8_t> data;  ///< width * height * channels bytes
};

/// Whether `bytes` start with the PNG signature.
bool looksLikePng(std::string_view bytes) noexcept;

/// Decodes a PNG of any colour type and depth to 8-bit grey or RGB (palettes
/// expanded, alpha and transparency dropped, 16 bits scaled). Throws
/// ParseError naming `file` and the byte offset for a malformed file, or one
/// whose header claims more pixels than the file can hold.
PngPixels decodePng(const std::string& file, std::string_view bytes);

/// Encodes width x height packed 8-bit pixels with `channels` 1 (grey) or 3
/// (RGB). Throws ParameterError for a bad size or channel count, scout::Error
/// when libpng fails.
std::string encodePng(int width, int height, int channels, const std::uint8_t* pixels);

}  // namespace scout::io
