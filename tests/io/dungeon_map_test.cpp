#include "scout/io/dungeon_map.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "io/io_test_support.hpp"
#include "scout/core/error.hpp"
#include "scout/io/map_file.hpp"
#include "scout/io/png_codec.hpp"

namespace scout::io {
namespace {

using test::TempDir;

struct Rgb {
  std::uint8_t r, g, b;
};
// The colours of the published DungeonMaps (read off their files).
constexpr Rgb kWall{127, 127, 127};
constexpr Rgb kFloor{195, 195, 194};
constexpr Rgb kMarker{255, 216, 0};  // luma 208.71: grey 208

// A hand-made RGB image: floor inside a one-pixel wall, with a marker block.
class Image {
 public:
  Image(int width, int height)
      : width_(width), height_(height), pixels_(static_cast<std::size_t>(3 * width * height)) {
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) {
        set(x, y, x == 0 || y == 0 || x == width - 1 || y == height - 1 ? kWall : kFloor);
      }
    }
  }
  void set(int x, int y, Rgb c) {
    const auto i = static_cast<std::size_t>(3 * (y * width_ + x));
    pixels_[i] = c.r;
    pixels_[i + 1] = c.g;
    pixels_[i + 2] = c.b;
  }
  void block(int x0, int y0, int side, Rgb c) {
    for (int y = y0; y < y0 + side; ++y)
      for (int x = x0; x < x0 + side; ++x) set(x, y, c);
  }
  void write(const std::filesystem::path& path) const {
    test::writeBytes(path, encodePng(width_, height_, 3, pixels_.data()));
  }

 private:
  int width_;
  int height_;
  std::vector<std::uint8_t> pixels_;
};

TEST(DungeonMap, GreyIsTheTruncatedLumaOfScikitImage) {
  EXPECT_EQ(dungeonGrey(255, 216, 0), 208);  // 54.19 + 154.53 + 0
  EXPECT_EQ(dungeonGrey(195, 195, 194), 194);
  EXPECT_EQ(dungeonGrey(127, 127, 127), 127);
  // Grey pixels keep their level although the weights' sum rounds below 1.
  for (int v = 0; v < 256; ++v) {
    const auto g = static_cast<std::uint8_t>(v);
    EXPECT_EQ(dungeonGrey(g, g, g), v);
  }
  EXPECT_EQ(dungeonGrey(255, 0, 255), 72);  // magenta: dark by luma, bright by average
}

TEST(DungeonMap, GreyAbove150IsFreeAndTheMarkersPixel128IsTheStart) {
  TempDir dir;
  Image image(40, 30);
  image.block(10, 5, 16, kMarker);
  image.set(3, 3, Rgb{150, 150, 150});
  image.set(4, 3, Rgb{151, 151, 151});
  image.set(5, 3, Rgb{255, 0, 255});
  image.write(dir / "d.png");

  const DungeonMap map = readDungeonMap(dir / "d.png");
  EXPECT_EQ(map.cells(Cell{0, 0}), CellState::Occupied);
  EXPECT_EQ(map.cells(Cell{1, 1}), CellState::Free);
  EXPECT_EQ(map.cells(Cell{3, 3}), CellState::Occupied);  // 150 is not > 150
  EXPECT_EQ(map.cells(Cell{4, 3}), CellState::Free);
  EXPECT_EQ(map.cells(Cell{5, 3}), CellState::Occupied);
  EXPECT_EQ(map.cells(Cell{12, 9}), CellState::Free);  // the marker is floor
  ASSERT_EQ(map.marker.size(), 256U);
  EXPECT_EQ(map.marker.front(), (Cell{10, 5}));
  // Row-major index 127: row 7 of the block, its last column (ARiADNE's start).
  ASSERT_TRUE(map.start.has_value());
  EXPECT_EQ(*map.start, (Cell{25, 12}));
}

TEST(DungeonMap, AFewMarkerPixelsGiveTheLastAsStart) {
  TempDir dir;
  Image image(12, 12);
  image.set(3, 4, kMarker);
  image.set(7, 6, kMarker);
  image.write(dir / "few.png");
  const DungeonMap map = readDungeonMap(dir / "few.png");
  ASSERT_EQ(map.marker.size(), 2U);
  EXPECT_EQ(*map.start, (Cell{7, 6}));
}

TEST(DungeonMap, ReadMapChoosesTheRuleByTheMarkerUnlessTold) {
  TempDir dir;
  Image marked(20, 20);
  marked.set(5, 5, Rgb{255, 0, 255});
  marked.block(2, 2, 2, kMarker);
  marked.write(dir / "marked.png");
  Image plain(20, 20);
  plain.set(5, 5, Rgb{255, 0, 255});
  plain.write(dir / "plain.png");

  const MapFile automatic = readMap(dir / "marked.png");
  EXPECT_EQ(automatic.cells(Cell{5, 5}), CellState::Occupied);  // the luma rule
  EXPECT_EQ(automatic.start, (Cell{3, 3}));
  // Without a marker the automatic rule is the plain one: the average (170) is light.
  const MapFile unmarked = readMap(dir / "plain.png");
  EXPECT_EQ(unmarked.cells(Cell{5, 5}), CellState::Free);
  EXPECT_FALSE(unmarked.start.has_value());

  MapReadOptions options;
  options.image_rule = ImageRule::Plain;
  const MapFile forced_plain = readMap(dir / "marked.png", options);
  EXPECT_EQ(forced_plain.cells(Cell{5, 5}), CellState::Free);
  EXPECT_FALSE(forced_plain.start.has_value());
  options.image_rule = ImageRule::Dungeon;
  const MapFile forced = readMap(dir / "plain.png", options);
  EXPECT_EQ(forced.cells(Cell{5, 5}), CellState::Occupied);
  EXPECT_FALSE(forced.start.has_value());
}

TEST(DungeonMap, DownsamplingCoarsensAndMovesTheStart) {
  TempDir dir;
  Image image(32, 16);
  image.block(8, 4, 4, kMarker);  // 16 pixels: the last, (11, 7), is the start: coarse (2, 1)
  image.write(dir / "d.png");
  MapReadOptions options;
  options.downsample = 4;
  const MapFile file = readMap(dir / "d.png", options);
  EXPECT_EQ(file.cells.width(), 8);
  EXPECT_EQ(file.cells.height(), 4);
  // The wall pixel at the border makes every border coarse cell occupied.
  EXPECT_EQ(file.cells(Cell{0, 1}), CellState::Occupied);
  EXPECT_EQ(file.cells(Cell{2, 1}), CellState::Free);
  EXPECT_EQ(file.start, (Cell{2, 1}));
  EXPECT_DOUBLE_EQ(file.ros.resolution, RosMetadata{}.resolution * 4);
}

TEST(DungeonMap, AStartOnACoarseWallMovesToTheNearestFreeCell) {
  TempDir dir;
  Image image(16, 8);
  image.set(1, 1, kMarker);  // coarse (0, 0) holds border walls
  image.write(dir / "d.png");
  MapReadOptions options;
  options.downsample = 2;
  const MapFile file = readMap(dir / "d.png", options);
  ASSERT_EQ(file.cells(Cell{0, 0}), CellState::Occupied);
  EXPECT_EQ(file.start, (Cell{1, 1}));
}

TEST(DungeonMap, BadOptionsAndRulesNameTheParameter) {
  MapReadOptions options;
  options.downsample = 0;
  EXPECT_THROW(options.validate(), ParameterError);
  options.downsample = 65;
  try {
    options.validate();
    FAIL();
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.name(), "downsample");
  }
  EXPECT_EQ(parseImageRule("dungeon"), ImageRule::Dungeon);
  try {
    parseImageRule("ariadne", "--image-rule");
    FAIL();
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.name(), "--image-rule");
  }
}

TEST(DungeonMap, ReadsEveryPublishedMapOfTheSampleWithAStartOnFloor) {
  const std::filesystem::path folder = std::filesystem::path(SCOUT_DATA_DIR) / "dungeon/train";
  int read = 0;
  for (const char* name : {"1.png", "103.png", "img_997.png"}) {
    const MapFile file = readMap(folder / name);
    ASSERT_EQ(file.cells.width(), 640);
    ASSERT_EQ(file.cells.height(), 480);
    ASSERT_TRUE(file.start.has_value()) << name;
    EXPECT_EQ(file.cells(*file.start), CellState::Free) << name;
    ++read;
  }
  EXPECT_EQ(read, 3);
  // 1.png: the marker block spans rows 256..271 and columns 432..447.
  EXPECT_EQ(readMap(folder / "1.png").start, (Cell{447, 263}));
}

}  // namespace
}  // namespace scout::io
