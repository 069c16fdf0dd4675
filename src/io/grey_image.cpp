#include <png.h>

#include <algorithm>
#include <array>
#include <csetjmp>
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
#include "scout/io/map_file.hpp"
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

// --- PNG (libpng) ----------------------------------------------------------------

constexpr std::size_t kPngSignatureBytes = 8;
// Deflate expands at most about 1032:1, which bounds the pixels a PNG of a given
// size can hold and lets a lying header be refused before any allocation.
constexpr std::uint64_t kMaxDeflateRatio = 1032;

// What the libpng callbacks share: the input (with how much was consumed, for
// error offsets) or the output, and the first error message.
struct PngStream {
  std::string_view input;
  std::size_t offset = 0;
  std::string* output = nullptr;
  std::array<char, 256> error{};
};

PngStream& streamOf(png_structp png, bool io) {
  return *static_cast<PngStream*>(io ? png_get_io_ptr(png) : png_get_error_ptr(png));
}

// libpng's own handler prints to stderr before jumping; this one keeps the
// message for the exception instead.
void onPngError(png_structp png, png_const_charp message) {
  PngStream& stream = streamOf(png, false);
  std::snprintf(stream.error.data(), stream.error.size(), "%s", message);
  png_longjmp(png, 1);
}

// Warnings (a bad colour profile, say) do not change the pixels.
void onPngWarning(png_structp /*png*/, png_const_charp /*message*/) {}

void readPngBytes(png_structp png, png_bytep out, png_size_t count) {
  PngStream& stream = streamOf(png, true);
  if (count > stream.input.size() - stream.offset) png_error(png, "unexpected end of file");
  std::memcpy(out, stream.input.data() + stream.offset, count);
  stream.offset += count;
}

void writePngBytes(png_structp png, png_bytep data, png_size_t count) {
  bool stored = true;
  try {
    streamOf(png, true).output->append(reinterpret_cast<const char*>(data), count);
  } catch (const std::bad_alloc&) {
    stored = false;
  }
  // Outside the handler: jumping out of a catch block would leak the exception.
  if (!stored) png_error(png, "out of memory");
}

void flushPng(png_structp /*png*/) {}

// libpng reports errors by longjmp to the innermost setjmp. Every call into
// libpng goes through here, and `step` must own no object with a destructor,
// since longjmp skips destructors (references and pointers are fine).
template <typename Step>
bool pngStep(png_structp png, const Step& step) {
  if (setjmp(png_jmpbuf(png)) != 0) return false;
  step();
  return true;
}

// Owns libpng's read or write structures.
class PngHandle {
 public:
  PngHandle(bool reading, PngStream& stream) : reading_(reading) {
    png_ = reading
               ? png_create_read_struct(PNG_LIBPNG_VER_STRING, &stream, onPngError, onPngWarning)
               : png_create_write_struct(PNG_LIBPNG_VER_STRING, &stream, onPngError, onPngWarning);
    if (png_ != nullptr) info_ = png_create_info_struct(png_);
    if (png_ == nullptr || info_ == nullptr) {
      destroy();
      throw std::bad_alloc();
    }
    if (reading) {
      png_set_read_fn(png_, &stream, readPngBytes);
    } else {
      png_set_write_fn(png_, &stream, writePngBytes, flushPng);
    }
  }
  PngHandle(const PngHandle&) = delete;
  PngHandle& operator=(const PngHandle&) = delete;
  ~PngHandle() { destroy(); }

  [[nodiscard]] png_structp png() const noexcept { return png_; }
  [[nodiscard]] png_infop info() const noexcept { return info_; }

 private:
  void destroy() noexcept {
    if (reading_) {
      png_destroy_read_struct(&png_, info_ != nullptr ? &info_ : nullptr, nullptr);
    } else {
      png_destroy_write_struct(&png_, info_ != nullptr ? &info_ : nullptr);
    }
  }

  bool reading_;
  png_structp png_ = nullptr;
  png_infop info_ = nullptr;
};

// Asks libpng for 8-bit grey or RGB rows whatever the file holds; alpha and
// transparency are dropped because a map has no use for them.
void requestGreyOrRgb8(png_structp png, png_infop info) {
  const int colour = png_get_color_type(png, info);
  if (colour == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (colour == PNG_COLOR_TYPE_GRAY && png_get_bit_depth(png, info) < 8) {
    png_set_expand_gray_1_2_4_to_8(png);
  }
  if (png_get_bit_depth(png, info) == 16) png_set_scale_16(png);
  // Palette expansion turns tRNS into alpha, so that case is stripped too.
  if ((colour & PNG_COLOR_MASK_ALPHA) != 0 || png_get_valid(png, info, PNG_INFO_tRNS) != 0) {
    png_set_strip_alpha(png);
  }
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
}

void sumChannels(const std::vector<png_byte>& rows, std::size_t channels,
                 Grid<std::uint16_t>& sums) {
  for (std::size_t i = 0; i < sums.size(); ++i) {
    unsigned sum = 0;
    for (std::size_t c = 0; c < channels; ++c) sum += rows[i * channels + c];
    sums[i] = static_cast<std::uint16_t>(sum);
  }
}

class PngParser {
 public:
  PngParser(std::string file, std::string_view bytes) : file_(std::move(file)) {
    stream_.input = bytes;
  }

  detail::ChannelSums parse() {
    const std::string_view signature = stream_.input.substr(0, kPngSignatureBytes);
    if (signature.size() < kPngSignatureBytes ||
        png_sig_cmp(reinterpret_cast<png_const_bytep>(signature.data()), 0, kPngSignatureBytes) !=
            0) {
      throw ParseError(file_, Offset{0}, "expected the PNG signature, got " + inQuotes(signature));
    }
    PngHandle handle(true, stream_);
    png_structp png = handle.png();
    png_infop info = handle.info();
    check(pngStep(png, [&] { png_read_info(png, info); }));
    const std::uint64_t width = png_get_image_width(png, info);
    const std::uint64_t height = png_get_image_height(png, info);
    checkSize(width, height, png_get_rowbytes(png, info));
    check(pngStep(png, [&] { requestGreyOrRgb8(png, info); }));
    const std::size_t channels = png_get_channels(png, info);
    const std::size_t row_bytes = png_get_rowbytes(png, info);
    if ((channels != 1 && channels != 3) || row_bytes != width * channels) {
      throw ParseError(file_, Offset{stream_.offset}, "PNG: unsupported pixel layout");
    }
    std::vector<png_byte> buffer(row_bytes * height);
    std::vector<png_bytep> rows(height);
    for (std::size_t y = 0; y < rows.size(); ++y) rows[y] = buffer.data() + y * row_bytes;
    check(pngStep(png, [&] {
      png_read_image(png, rows.data());
      png_read_end(png, nullptr);
    }));
    detail::ChannelSums image{
        Grid<std::uint16_t>(static_cast<int>(width), static_cast<int>(height)),
        static_cast<int>(channels)};
    sumChannels(buffer, channels, image.sums);
    return image;
  }

 private:
  void check(bool ok) const {
    if (!ok) {
      throw ParseError(file_, Offset{stream_.offset}, "PNG: " + std::string(stream_.error.data()));
    }
  }

  void checkSize(std::uint64_t width, std::uint64_t height, std::uint64_t file_row_bytes) const {
    // The header's size fields sit at bytes 16..23 (after signature and IHDR tag).
    constexpr std::size_t kSizeOffset = 16;
    if (const auto why = detail::tooManyCells(width, height)) {
      throw ParseError(file_, Offset{kSizeOffset}, "PNG: " + *why);
    }
    const std::uint64_t raw_bytes = (file_row_bytes + 1) * height;
    if (raw_bytes > kMaxDeflateRatio * stream_.input.size()) {
      throw ParseError(file_, Offset{kSizeOffset},
                       "PNG: header says " + std::to_string(width) + " x " +
                           std::to_string(height) + " pixels, more than the " +
                           std::to_string(stream_.input.size()) + "-byte file can hold");
    }
  }

  std::string file_;
  PngStream stream_;
};

std::string encodePng(const Grid<std::uint8_t>& pixels) {
  std::string bytes;
  PngStream stream;
  stream.output = &bytes;
  PngHandle handle(false, stream);
  png_structp png = handle.png();
  png_infop info = handle.info();
  std::vector<png_bytep> rows(static_cast<std::size_t>(pixels.height()));
  for (std::size_t y = 0; y < rows.size(); ++y) {
    // libpng's row type is non-const although writing never modifies the rows.
    rows[y] = const_cast<png_bytep>(pixels.data() + y * static_cast<std::size_t>(pixels.width()));
  }
  const bool ok = pngStep(png, [&] {
    png_set_IHDR(png, info, static_cast<png_uint_32>(pixels.width()),
                 static_cast<png_uint_32>(pixels.height()), 8, PNG_COLOR_TYPE_GRAY,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    png_write_image(png, rows.data());
    png_write_end(png, nullptr);
  });
  if (!ok) throw Error("cannot encode PNG: " + std::string(stream.error.data()));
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
  if (bytes.size() >= kPngSignatureBytes &&
      png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, kPngSignatureBytes) == 0) {
    return ImageFormat::Png;
  }
  throw ParseError(path.string(), Offset{0},
                   "unrecognised image: expected a PGM (P2 or P5) or PNG file");
}

}  // namespace

namespace detail {

ChannelSums readChannelSums(const std::filesystem::path& path) {
  const std::string bytes = readFileBytes(path);
  if (imageFormatOf(path, bytes) == ImageFormat::Png)
    return PngParser(path.string(), bytes).parse();
  const Grid<std::uint8_t> grey = PgmParser(path.string(), bytes).parse();
  ChannelSums image{Grid<std::uint16_t>(grey.width(), grey.height()), 1};
  std::copy(grey.begin(), grey.end(), image.sums.begin());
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
    writeFileAtomically(path, encodePng(pixels));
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

}  // namespace scout::io
