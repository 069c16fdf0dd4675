#include "scout/viz/image.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>

#include "scout/core/error.hpp"
#include "scout/io/atomic_file.hpp"
#include "scout/io/png_codec.hpp"

namespace scout::viz {
namespace {

// Rows are handed to the PNG encoder straight from the image, which needs packed RGB.
static_assert(sizeof(Rgb) == 3 && alignof(Rgb) == 1);

[[noreturn]] void failWrite(const std::filesystem::path& path, const std::string& why) {
  throw Error("cannot write " + path.string() + ": " + why);
}

}  // namespace

void writePng(const std::filesystem::path& path, const Image& image) {
  if (image.empty()) {
    failWrite(path, "empty image (" + std::to_string(image.width()) + " x " +
                        std::to_string(image.height()) + " pixels)");
  }
  io::writeFileAtomically(path,
                          io::encodePng(image.width(), image.height(), 3,
                                        reinterpret_cast<const std::uint8_t*>(&image(Cell{0, 0}))));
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
