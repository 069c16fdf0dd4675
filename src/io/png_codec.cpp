// The one libpng wrapper of scout: map reading (grey_image.cpp) and pictures
// (scout::viz) both go through it.
#include "scout/io/png_codec.hpp"

#include <png.h>

#include <array>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <limits>
#include <new>
#include <string>
#include <utility>
#include <vector>

#include "scout/core/error.hpp"
#include "scout/io/map_file.hpp"
#include "text_reader.hpp"

namespace scout::io {

namespace {

using detail::inQuotes;
using Offset = ParseError::ByteOffset;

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

class PngParser {
 public:
  PngParser(std::string file, std::string_view bytes) : file_(std::move(file)) {
    stream_.input = bytes;
  }

  PngPixels parse() {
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
    return PngPixels{static_cast<int>(width), static_cast<int>(height), static_cast<int>(channels),
                     std::move(buffer)};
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

}  // namespace

bool looksLikePng(std::string_view bytes) noexcept {
  return bytes.size() >= kPngSignatureBytes &&
         png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, kPngSignatureBytes) == 0;
}

PngPixels decodePng(const std::string& file, std::string_view bytes) {
  return PngParser(file, bytes).parse();
}

std::string encodePng(int width, int height, int channels, const std::uint8_t* pixels) {
  requireInRange("PNG width", width, 1, std::numeric_limits<int>::max());
  requireInRange("PNG height", height, 1, std::numeric_limits<int>::max());
  if (channels != 1 && channels != 3) {
    throw ParameterError("PNG channels", std::to_string(channels), "1 (grey) or 3 (RGB)");
  }
  std::string bytes;
  PngStream stream;
  stream.output = &bytes;
  PngHandle handle(false, stream);
  png_structp png = handle.png();
  png_infop info = handle.info();
  const auto row_bytes = static_cast<std::size_t>(width) * static_cast<std::size_t>(channels);
  std::vector<png_bytep> rows(static_cast<std::size_t>(height));
  for (std::size_t y = 0; y < rows.size(); ++y) {
    // libpng's row type is non-const although writing never modifies the rows.
    rows[y] = const_cast<png_bytep>(pixels + y * row_bytes);
  }
  const int colour = channels == 1 ? PNG_COLOR_TYPE_GRAY : PNG_COLOR_TYPE_RGB;
  const bool ok = pngStep(png, [&] {
    png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
                 colour, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    png_write_image(png, rows.data());
    png_write_end(png, nullptr);
  });
  if (!ok) throw Error("cannot encode PNG: " + std::string(stream.error.data()));
  return bytes;
}

}  // namespace scout::io
