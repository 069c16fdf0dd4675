#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <new>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "channel_sums.hpp"
#include "file_access.hpp"
#include "scout/core/error.hpp"
#include "scout/io/dungeon_map.hpp"
#include "scout/io/map_file.hpp"
#include "scout/io/png_codec.hpp"
#include "text_reader.hpp"

namespace scout::io {

namespace {

using detail::inQuotes;
using Offset = ParseError::ByteOffset;

// --- PGM (netpbm P2 plain and P5 binary) --------------------------------------

constexpr std::uint64_t kMaxPgmValue = 65535;

// Netpbm allows any maxval; map users want 8 bits, so values are rescaled with
// rounding (identity for the usual maxval 255).
std::uint8_t scaleTo8Bits(std::uint64_t value, std::uint64_t maxval) {
  return static_cast<std::uint8_t>((value * 255 + maxval / 2) / maxval);
}

class PgmParser {
 public:
  PgmParser(std::string file, std::string_view bytes) : file_(std::move(file)), bytes_(bytes) {}

  Grid<std::uint8_t> parse() {
    const bool plain = readMagic();
    const std::uint64_t width = headerNumber("width", detail::kMaxCells);
    const std::uint64_t height = headerNumber("height", detail::kMaxCells);
    if (const auto why = detail::tooManyCells(width, height)) fail(pos_, *why);
    const std::uint64_t maxval = readMaxval();
    Grid<std::uint8_t> pixels =
        plain ? readPlainRaster(width, height, maxval) : readBinaryRaster(width, height, maxval);
    if (!detail::isBlank(bytes_.substr(pos_))) {
      fail(pos_, std::to_string(bytes_.size() - pos_) + " unexpected bytes after the " +
                     std::to_string(width) + " x " + std::to_string(height) + " raster");
    }
    return pixels;
  }

 private:
  bool readMagic() {
    const std::string_view magic = bytes_.substr(0, 2);
    if (magic != "P2" && magic != "P5") {
      fail(0, "expected the PGM magic 'P2' or 'P5', got " + inQuotes(magic));
    }
    pos_ = 2;
    return magic == "P2";
  }

  // Header fields are separated by whitespace and "#" comments running to the
  // end of the line.
  void skipSpaceAndComments() {
    while (pos_ < bytes_.size()) {
      if (bytes_[pos_] == '#') {
        pos_ = std::min(bytes_.find_first_of("\r\n", pos_), bytes_.size());
      } else if (detail::isSpace(bytes_[pos_])) {
        ++pos_;
      } else {
        return;
      }
    }
  }

  std::string_view nextToken() {
    const std::size_t start = pos_;
    while (pos_ < bytes_.size() && !detail::isSpace(bytes_[pos_]) && bytes_[pos_] != '#') ++pos_;
    return bytes_.substr(start, pos_ - start);
  }

  // A header field in 1..max after the whitespace that must precede it.
  std::uint64_t headerNumber(const std::string& name, std::uint64_t max) {
    if (pos_ < bytes_.size() && !detail::isSpace(bytes_[pos_]) && bytes_[pos_] != '#') {
      fail(pos_, "expected whitespace before the " + name);
    }
    skipSpaceAndComments();
    const std::size_t offset = pos_;
    const std::string_view token = nextToken();
    const std::string expected = "expected the " + name + " (a positive integer), ";
    if (token.empty()) fail(offset, expected + "found the end of the file");
    const auto value = detail::parseUnsigned(token);
    if (!value) fail(offset, expected + "got " + inQuotes(token));
    if (*value == 0 || *value > max) {
      fail(offset,
           name + " " + std::string(token) + " out of range: expected 1.." + std::to_string(max));
    }
    return *value;
  }

  std::uint64_t readMaxval() {
    const std::uint64_t maxval = headerNumber("maxval", kMaxPgmValue);
    // Exactly one whitespace byte separates the header from the raster.
    if (pos_ >= bytes_.size()) fail(pos_, "expected the raster, found the end of the file");
    if (!detail::isSpace(bytes_[pos_])) fail(pos_, "expected one whitespace byte after maxval");
    ++pos_;
    return maxval;
  }

  Grid<std::uint8_t> readBinaryRaster(std::uint64_t width, std::uint64_t height,
                                      std::uint64_t maxval) {
    const std::uint64_t bytes_per_sample = maxval > 255 ? 2 : 1;
    const std::uint64_t needed = width * height * bytes_per_sample;
    const std::uint64_t present = bytes_.size() - pos_;
    if (present < needed) {
      fail(pos_, "truncated raster: expected " + std::to_string(needed) + " pixel bytes (" +
                     std::to_string(width) + " x " + std::to_string(height) + " x " +
                     std::to_string(bytes_per_sample) + "), found " + std::to_string(present));
    }
    Grid<std::uint8_t> pixels(static_cast<int>(width), static_cast<int>(height));
    for (std::uint8_t& pixel : pixels) {
      std::uint64_t value = static_cast<unsigned char>(bytes_[pos_]);
      if (bytes_per_sample == 2) {
        value = (value << 8) | static_cast<unsigned char>(bytes_[pos_ + 1]);
      }
      pixel = checkedSample(value, maxval, pos_);
      pos_ += bytes_per_sample;
    }
    return pixels;
  }

  Grid<std::uint8_t> readPlainRaster(std::uint64_t width, std::uint64_t height,
                                     std::uint64_t maxval) {
    // Each value takes a digit and a separator, which bounds the count before
    // the grid is allocated.
    const std::uint64_t count = width * height;
    const std::uint64_t present = bytes_.size() - pos_;
    if (present < 2 * count - 1) {
      fail(pos_, "truncated raster: expected " + std::to_string(count) + " pixel values (" +
                     std::to_string(width) + " x " + std::to_string(height) + "), only " +
                     std::to_string(present) + " bytes left");
    }
    Grid<std::uint8_t> pixels(static_cast<int>(width), static_cast<int>(height));
    for (std::size_t i = 0; i < pixels.size(); ++i) {
      while (pos_ < bytes_.size() && detail::isSpace(bytes_[pos_])) ++pos_;
      const std::size_t offset = pos_;
      const std::string_view token = nextToken();
      const auto value = detail::parseUnsigned(token);
      if (!value) {
        fail(offset, "expected pixel value " + std::to_string(i + 1) + " of " +
                         std::to_string(count) + ", got " +
                         (token.empty() ? std::string("the end of the file") : inQuotes(token)));
      }
      pixels[i] = checkedSample(*value, maxval, offset);
    }
    return pixels;
  }

  std::uint8_t checkedSample(std::uint64_t value, std::uint64_t maxval, std::size_t offset) const {
    if (value > maxval) {
      fail(offset,
           "pixel value " + std::to_string(value) + " exceeds maxval " + std::to_string(maxval));
    }
    return scaleTo8Bits(value, maxval);
  }

  [[noreturn]] void fail(std::size_t offset, const std::string& what) const {
    throw ParseError(file_, Offset{offset}, what);
  }

  std::string file_;
  std::string_view bytes_;
  std::size_t pos_ = 0;
};

std::string encodePgm(const Grid<std::uint8_t>& pixels) {
  std::string bytes =
      "P5\n" + std::to_string(pixels.width()) + " " + std::to_string(pixels.height()) + "\n255\n";
  bytes.append(reinterpret_cast<const char*>(pixels.data()), pixels.size());
  return bytes;
}

// --- dispatch --------------------------------------------------------------------

enum class ImageFormat { Pgm, Png };

ImageFormat imageFormatOf(const std::filesystem::path& path, std::string_view bytes) {
  const std::string extension = detail::lowerExtension(path);
  if (extension == ".pgm") return ImageFormat::Pgm;
  if (extension == ".png") return ImageFormat::Png;
  // ROS YAMLs may name images with any extension; trust the content then.
  if (bytes.substr(0, 2) == "P2" || bytes.substr(0, 2) == "P5") return ImageFormat::Pgm;
  if (looksLikePng(bytes)) {
    return ImageFormat::Png;
  }
  throw ParseError(path.string(), Offset{0},
                   "unrecognised image: expected a PGM (P2 or P5) or PNG file");
}

}  // namespace

namespace detail {

PngPixels readImagePixels(const std::filesystem::path& path) {
  const std::string bytes = readFileBytes(path);
  if (imageFormatOf(path, bytes) == ImageFormat::Png) return decodePng(path.string(), bytes);
  Grid<std::uint8_t> grey = PgmParser(path.string(), bytes).parse();
  return PngPixels{grey.width(), grey.height(), 1, {grey.begin(), grey.end()}};
}

ChannelSums readChannelSums(const std::filesystem::path& path) {
  const PngPixels pixels = readImagePixels(path);
  ChannelSums image{Grid<std::uint16_t>(pixels.width, pixels.height), pixels.channels};
  const auto channels = static_cast<std::size_t>(pixels.channels);
  for (std::size_t i = 0; i < image.sums.size(); ++i) {
    unsigned sum = 0;
    for (std::size_t c = 0; c < channels; ++c) sum += pixels.data[i * channels + c];
    image.sums[i] = static_cast<std::uint16_t>(sum);
  }
  return image;
}

}  // namespace detail

Grid<std::uint8_t> readGreyImage(const std::filesystem::path& path) {
  const detail::ChannelSums image = detail::readChannelSums(path);
  const auto channels = static_cast<unsigned>(image.channels);
  Grid<std::uint8_t> grey(image.sums.width(), image.sums.height());
  // Averages to the nearest level.
  std::transform(image.sums.begin(), image.sums.end(), grey.begin(), [channels](unsigned sum) {
    return static_cast<std::uint8_t>((sum + channels / 2) / channels);
  });
  return grey;
}

void writeGreyImage(const std::filesystem::path& path, const Grid<std::uint8_t>& pixels) {
  detail::requireWritable(pixels);
  const std::string extension = detail::lowerExtension(path);
  if (extension == ".pgm") {
    writeFileAtomically(path, encodePgm(pixels));
  } else if (extension == ".png") {
    writeFileAtomically(path, encodePng(pixels.width(), pixels.height(), 1, pixels.data()));
  } else {
    throw ParameterError("extension of " + path.string(), "'" + path.extension().string() + "'",
                         ".pgm or .png");
  }
}

Grid<CellState> readImageMap(const std::filesystem::path& path) {
  const Grid<std::uint8_t> pixels = readGreyImage(path);
  Grid<CellState> cells(pixels.width(), pixels.height());
  std::transform(pixels.begin(), pixels.end(), cells.begin(), [](std::uint8_t grey) {
    return grey < 128 ? CellState::Occupied : CellState::Free;
  });
  return cells;
}

MapFile readImageMap(const std::filesystem::path& path, ImageRule rule) {
  if (rule == ImageRule::Plain) return MapFile{readImageMap(path), {}, std::nullopt};
  DungeonMap dungeon = readDungeonMap(path);
  // Without a marker an automatic read is a plain image, as before DungeonMaps.
  if (rule == ImageRule::Automatic && dungeon.marker.empty()) {
    return MapFile{readImageMap(path), {}, std::nullopt};
  }
  return MapFile{std::move(dungeon.cells), {}, dungeon.start};
}

}  // namespace scout::io
