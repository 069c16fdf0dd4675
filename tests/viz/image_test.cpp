#include "scout/viz/image.hpp"

#include <gtest/gtest.h>
#include <png.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "scout/core/error.hpp"
#include "support/temp_dir.hpp"

namespace scout::viz {
namespace {

namespace fs = std::filesystem;

constexpr Rgb kBlack{0, 0, 0};
constexpr Rgb kWhite{255, 255, 255};
constexpr Rgb kRed{255, 0, 0};
constexpr Rgb kGreen{0, 255, 0};
constexpr Rgb kBlue{0, 0, 255};

class ImageTest : public ::testing::Test {
 protected:
  void SetUp() override {
    tmp_ = std::make_unique<scout::testing::TempDir>("viz");
    dir_ = tmp_->path();
  }
  void TearDown() override { tmp_.reset(); }
  std::unique_ptr<scout::testing::TempDir> tmp_;
  fs::path dir_;
};

Image readPng(const fs::path& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&png, path.c_str()) == 0) {
    ADD_FAILURE() << path << ": " << png.message;
    return {};
  }
  EXPECT_EQ(png.format, static_cast<png_uint_32>(PNG_FORMAT_RGB)) << "8-bit RGB, no alpha";
  png.format = PNG_FORMAT_RGB;
  Image image(static_cast<int>(png.width), static_cast<int>(png.height));
  EXPECT_NE(png_image_finish_read(&png, nullptr, image.data(), 0, nullptr), 0) << png.message;
  return image;
}

std::string readBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

Image sample() {
  Image image(3, 2);
  image(Cell{0, 0}) = kRed;
  image(Cell{1, 0}) = kGreen;
  image(Cell{2, 0}) = kBlue;
  image(Cell{0, 1}) = Rgb{1, 2, 3};
  image(Cell{1, 1}) = kWhite;
  image(Cell{2, 1}) = Rgb{200, 100, 50};
  return image;
}

// The pixels that differ between two images of the same size.
std::vector<Cell> changed(const Image& a, const Image& b) {
  std::vector<Cell> cells;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!(a[i] == b[i])) cells.push_back(a.cell(i));
  }
  return cells;
}

TEST_F(ImageTest, WritePngReadsBackTheSamePixels) {
  const fs::path path = dir_ / "sample.png";
  writePng(path, sample());
  EXPECT_EQ(readPng(path), sample());
  EXPECT_FALSE(fs::exists(dir_ / "sample.png.tmp"));
}

TEST_F(ImageTest, WritePngIsByteIdenticalForTheSameImage) {
  writePng(dir_ / "a.png", sample());
  writePng(dir_ / "b.png", sample());
  const std::string bytes = readBytes(dir_ / "a.png");
  EXPECT_EQ(bytes, readBytes(dir_ / "b.png"));
  EXPECT_EQ(bytes.find("tIME"), std::string::npos);
  writePng(dir_ / "a.png", upscale(sample(), 2));
  EXPECT_EQ(readPng(dir_ / "a.png"), upscale(sample(), 2)) << "an existing file is replaced";
}

TEST_F(ImageTest, WritePngIntoMissingDirectoryThrowsAndLeavesNoFile) {
  const fs::path path = dir_ / "missing" / "x.png";
  try {
    writePng(path, sample());
    FAIL() << "expected scout::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir_ / "missing"));
}

TEST_F(ImageTest, WritePngOfEmptyImageThrows) {
  EXPECT_THROW(writePng(dir_ / "empty.png", Image{}), Error);
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST(Upscale, EachPixelBecomesABlock) {
  const Image big = upscale(sample(), 3);
  ASSERT_EQ(big.width(), 9);
  ASSERT_EQ(big.height(), 6);
  for (int y = 0; y < 6; ++y) {
    for (int x = 0; x < 9; ++x) EXPECT_EQ(big(Cell{x, y}), sample()(Cell{x / 3, y / 3}));
  }
  EXPECT_EQ(upscale(sample(), 1), sample());
  EXPECT_THROW(upscale(sample(), 0), ParameterError);
}

TEST(Hconcat, PlacesImagesSideBySideTopAligned) {
  const Image joined = hconcat({Image(2, 3, kRed), Image(1, 1, kGreen)}, 2, kBlue);
  ASSERT_EQ(joined.width(), 5);
  ASSERT_EQ(joined.height(), 3);
  const std::vector<std::string> expected = {"RRBBG", "RRBBB", "RRBBB"};
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 5; ++x) {
      const char c = expected[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)];
      EXPECT_EQ(joined(Cell{x, y}), c == 'R' ? kRed : c == 'G' ? kGreen : kBlue) << x << "," << y;
    }
  }
  EXPECT_TRUE(hconcat({}, 3, kBlue).empty());
  EXPECT_EQ(hconcat({sample()}, 4, kBlue), sample());
  EXPECT_THROW(hconcat({sample()}, -1, kBlue), ParameterError);
}

TEST(DrawText, ChangesPixelsInsideTheTextBoxOnly) {
  const Image blank(40, 20, kBlack);
  Image image = blank;
  drawText(image, 3, 4, "AB", kWhite, 2);
  const std::vector<Cell> cells = changed(blank, image);
  ASSERT_FALSE(cells.empty());
  int min_x = 1000, min_y = 1000, max_x = -1, max_y = -1;
  for (Cell c : cells) {
    EXPECT_EQ(image(c), kWhite);
    min_x = std::min(min_x, c.x);
    min_y = std::min(min_y, c.y);
    max_x = std::max(max_x, c.x);
    max_y = std::max(max_y, c.y);
  }
  // "A" fills its left column and top row, "B" its right column and bottom row.
  EXPECT_EQ(min_x, 3);
  EXPECT_EQ(min_y, 4);
  EXPECT_EQ(max_x, 3 + textWidth("AB", 2) - 1);
  EXPECT_EQ(max_y, 4 + textHeight(2) - 1);
  EXPECT_EQ(image(Cell{3, 4}), kBlack) << "the corner of A is empty";
  EXPECT_EQ(image(Cell{5, 4}), kWhite) << "the top bar of A, scaled by 2";
}

TEST(DrawText, LowerCaseIsDrawnAsUpperCase) {
  Image lower(60, 9, kBlack);
  Image upper = lower;
  drawText(lower, 1, 1, "scout", kWhite);
  drawText(upper, 1, 1, "SCOUT", kWhite);
  EXPECT_EQ(lower, upper);
}

TEST(DrawText, EveryGlyphIsDistinctAndUnknownCharactersAreBoxes) {
  std::set<std::vector<std::size_t>> seen;
  for (char c = ' '; c <= '_'; ++c) {
    Image image(5, 7, kBlack);
    drawText(image, 0, 0, std::string(1, c), kWhite);
    std::vector<std::size_t> bits;
    for (std::size_t i = 0; i < image.size(); ++i) {
      if (image[i] == kWhite) bits.push_back(i);
    }
    EXPECT_TRUE(seen.insert(bits).second) << "glyph '" << c << "' repeats another";
  }
  Image box(5, 7, kBlack);
  drawText(box, 0, 0, "~", kWhite);
  for (int y = 0; y < 7; ++y) {
    for (int x = 0; x < 5; ++x) {
      const bool border = x == 0 || y == 0 || x == 4 || y == 6;
      EXPECT_EQ(box(Cell{x, y}), border ? kWhite : kBlack) << x << "," << y;
    }
  }
}

TEST(DrawText, IsClippedAtTheEdges) {
  Image image(4, 4, kBlack);
  drawText(image, -3, -3, "8", kWhite);
  drawText(image, 2, 2, "H", kWhite);
  // (0, 0) shows glyph pixel (3, 3) of '8' (row ".###."), (1, 0) pixel (4, 3);
  // 'H' puts its left column at x = 2.
  EXPECT_EQ(image(Cell{0, 0}), kWhite);
  EXPECT_EQ(image(Cell{1, 0}), kBlack);
  EXPECT_EQ(image(Cell{2, 3}), kWhite);
  EXPECT_EQ(image(Cell{3, 3}), kBlack);
  EXPECT_THROW(drawText(image, 0, 0, "X", kWhite, 0), ParameterError);
}

TEST(TextWidth, CountsSixPixelsPerCharacterLessTheLastGap) {
  EXPECT_EQ(textWidth(""), 0);
  EXPECT_EQ(textWidth("A"), 5);
  EXPECT_EQ(textWidth("AB", 3), 33);
  EXPECT_EQ(textHeight(2), 14);
}

TEST(WithTitle, AddsABandWithTheTitleAboveTheImage) {
  const Image image(20, 5, kRed);
  const Image titled = withTitle(image, "A", kBlack, kWhite, 1);
  ASSERT_EQ(titled.width(), 20);
  ASSERT_EQ(titled.height(), 5 + 11);
  for (int y = 0; y < 5; ++y) {
    for (int x = 0; x < 20; ++x) EXPECT_EQ(titled(Cell{x, 11 + y}), kRed);
  }
  Image band = titled;
  for (int y = 11; y < titled.height(); ++y) {
    for (int x = 0; x < 20; ++x) band(Cell{x, y}) = kBlack;
  }
  Image expected(20, 16, kBlack);
  drawText(expected, (20 - 5) / 2, 2, "A", kWhite, 1);
  EXPECT_EQ(band, expected) << "the title is centred in a band of background";
}

TEST(WithTitle, WidensTheImageForALongTitle) {
  const Image titled = withTitle(Image(4, 2, kRed), "HELLO", kBlack, kWhite, 1);
  ASSERT_EQ(titled.width(), textWidth("HELLO") + 4);
  const int left = (titled.width() - 4) / 2;
  EXPECT_EQ(titled(Cell{left, 11}), kRed);
  EXPECT_EQ(titled(Cell{left + 3, 12}), kRed);
  EXPECT_EQ(titled(Cell{left - 1, 11}), kBlack);
  EXPECT_EQ(titled(Cell{left + 4, 12}), kBlack);
}

}  // namespace
}  // namespace scout::viz
