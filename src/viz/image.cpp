#include "scout/viz/image.hpp"

#include <png.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <limits>
#include <system_error>

#include "scout/core/error.hpp"

namespace scout::viz {
namespace {

// Rows are handed to libpng straight from the image, which needs packed RGB.
static_assert(sizeof(Rgb) == 3 && alignof(Rgb) == 1);

constexpr std::size_t kMessageSize = 200;

[[noreturn]] void onPngError(png_structp png, png_const_charp message) {
  std::snprintf(static_cast<char*>(png_get_error_ptr(png)), kMessageSize, "%s", message);
  png_longjmp(png, 1);
}

// libpng warnings (none are expected for plain RGB) would otherwise go to stderr.
void onPngWarning(png_structp, png_const_charp) {}

// libpng reports errors by longjmp, so this function keeps only trivially
// destructible locals; on failure it returns false with the reason in `message`.
bool encodePng(std::FILE* file, const Image& image, char* message) {
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, message, onPngError, onPngWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (info == nullptr) {
    std::snprintf(message, kMessageSize, "out of memory");
    png_destroy_write_struct(&png, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width()),
               static_cast<png_uint_32>(image.height()), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < image.height(); ++y) {
    png_write_row(png, reinterpret_cast<png_const_bytep>(&image(Cell{0, y})));
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

[[noreturn]] void failWrite(const std::filesystem::path& path, const std::string& why) {
  throw Error("cannot write " + path.string() + ": " + why);
}

}  // namespace

void writePng(const std::filesystem::path& path, const Image& image) {
  if (image.empty()) {
    failWrite(path, "empty image (" + std::to_string(image.width()) + " x " +
                        std::to_string(image.height()) + " pixels)");
  }
  std::filesystem::path temporary = path;
  temporary += ".tmp";
  std::FILE* file = std::fopen(temporary.c_str(), "wb");
  if (file == nullptr) failWrite(path, std::strerror(errno));
  char message[kMessageSize] = {};
  const bool encoded = encodePng(file, image, message);
  // fclose flushes, so a full disk may only show up here.
  const bool closed = std::fclose(file) == 0;
  const std::string close_error = closed ? "" : std::strerror(errno);
  std::error_code error;
  if (encoded && closed) std::filesystem::rename(temporary, path, error);
  if (!encoded || !closed || error) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    failWrite(path, !encoded ? message : !closed ? close_error : error.message());
  }
}

Image upscale(const Image& image, int factor) {
  requireInRange("upscale factor", factor, 1, 1024);
  Image out(image.width() * factor, image.height() * factor);
  for (int y = 0; y < out.height(); ++y) {
    for (int x = 0; x < out.width(); ++x) out(Cell{x, y}) = image(Cell{x / factor, y / factor});
  }
  return out;
}

Image hconcat(const std::vector<Image>& images, int gap, Rgb background) {
  requireInRange("hconcat gap", gap, 0, std::numeric_limits<int>::max());
  int width = 0;
  int height = 0;
  for (const Image& image : images) {
    width += image.width();
    height = std::max(height, image.height());
  }
  if (!images.empty()) width += gap * static_cast<int>(images.size() - 1);
  Image out(width, height, background);
  int left = 0;
  for (const Image& image : images) {
    for (int y = 0; y < image.height(); ++y) {
      for (int x = 0; x < image.width(); ++x) out(Cell{left + x, y}) = image(Cell{x, y});
    }
    left += image.width() + gap;
  }
  return out;
}

Image withTitle(const Image& image, const std::string& title, Rgb background, Rgb colour,
                int scale) {
  requireInRange("title scale", scale, 1, 64);
  const int margin = 2 * scale;
  const int band = textHeight(scale) + 2 * margin;
  const int text_width = textWidth(title, scale);
  const int width = std::max(image.width(), text_width + 2 * margin);
  Image out(width, band + image.height(), background);
  const int left = (width - image.width()) / 2;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) out(Cell{left + x, band + y}) = image(Cell{x, y});
  }
  drawText(out, (width - text_width) / 2, margin, title, colour, scale);
  return out;
}

}  // namespace scout::viz
