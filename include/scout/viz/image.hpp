#pragma once
/// RGB raster images and the files scout writes for people to look at.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "scout/grid/grid.hpp"

namespace scout::viz {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  friend constexpr bool operator==(Rgb, Rgb) noexcept = default;
};

/// An RGB image, row-major, (0, 0) top-left.
using Image = Grid<Rgb>;

/// Writes an 8-bit RGB PNG (no timestamps: same image, same bytes), through
/// `path` + ".tmp" and a rename. Throws scout::Error naming the path on failure
/// (an empty image included), leaving no file behind.
void writePng(const std::filesystem::path& path, const Image& image);

/// Each pixel becomes a factor x factor block (factor 1..1024).
Image upscale(const Image& image, int factor);

/// Images side by side, top-aligned, separated by `gap` (>= 0) pixels of
/// `background`, which also fills below the shorter images.
Image hconcat(const std::vector<Image>& images, int gap, Rgb background);

/// Draws `text` (ASCII; lower case drawn as upper case) with a built-in 5 x 7
/// pixel font scaled by `scale` (1..64), top-left at (x, y) [pixels]; clipped
/// at the edges. Characters are 6 * scale apart; ASCII 32..95 have glyphs, any
/// other character is drawn as a box. Only glyph pixels are touched.
void drawText(Image& image, int x, int y, const std::string& text, Rgb colour, int scale = 1);

/// Width [pixels] drawText covers: 6 * scale per character less the gap after
/// the last one; 0 for empty text.
[[nodiscard]] int textWidth(const std::string& text, int scale = 1);
/// Height [pixels] drawText covers.
[[nodiscard]] constexpr int textHeight(int scale = 1) noexcept { return 7 * scale; }

/// Adds a band of textHeight(scale) + 4 * scale pixels above the image with
/// `title` centred in it. A title wider than the image widens the result (the
/// image is then centred below it).
Image withTitle(const Image& image, const std::string& title, Rgb background, Rgb colour,
                int scale = 2);

/// Animated GIF writer (giflib), looping forever. Frames must all have the
/// size given to the constructor. The file has one global palette of 256
/// entries, filled with the distinct colours in the order they first appear;
/// once it is full, new colours are drawn as the nearest palette colour, so
/// use few, flat colours (episode frames have a handful).
class GifWriter {
 public:
  /// Opens `path` (written through `path` + ".tmp", renamed on close()).
  /// Throws scout::Error naming the path when it cannot be opened, and
  /// ParameterError for a size outside 1..65535.
  GifWriter(const std::filesystem::path& path, int width, int height);
  ~GifWriter();
  GifWriter(const GifWriter&) = delete;
  GifWriter& operator=(const GifWriter&) = delete;

  /// Appends a frame shown for `delay_cs` (0..65535) hundredths of a second.
  /// Throws scout::Error on a size mismatch, after close(), or on failure.
  void addFrame(const Image& frame, int delay_cs);
  /// Finishes the file; throws scout::Error on failure, no frame added
  /// included, and then leaves no file. Called by the destructor if not called
  /// before (errors are then swallowed); later calls do nothing.
  void close();

 private:
  struct State;
  State* state_ = nullptr;
};

}  // namespace scout::viz
