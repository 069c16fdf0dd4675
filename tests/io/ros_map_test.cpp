#include <gtest/gtest.h>

#include <array>
#include <limits>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "io/io_test_support.hpp"
#include "scout/io/map_file.hpp"

namespace scout::io {
namespace {

using test::contains;
using test::parseErrorOf;
using test::TempDir;
using namespace std::string_literals;

// What STATS.txt says about one map: image size and map_server's counts.
struct ExpectedMap {
  int width = 0;
  int height = 0;
  std::size_t occupied = 0;
  std::size_t free = 0;
  std::size_t unknown = 0;
};

// STATS.txt gives both loaders' counts; the README names map_server's strict
// comparisons as the convention, so those are the ones checked.
std::map<std::string, ExpectedMap> readStats() {
  std::istringstream stats(test::readBytes(test::dataDir() / "rosmaps" / "STATS.txt"));
  const std::regex header(R"(^(\S+\.yaml): .* (\d+)x(\d+) px;)");
  const std::regex counts(
      R"(^\s*ROS1 map_server \(strict >,<\):\s+occupied\(100\)=(\d+) free\(0\)=(\d+) )"
      R"(unknown\(-1\)=(\d+))");
  std::map<std::string, ExpectedMap> maps;
  std::string current;
  std::string line;
  std::smatch match;
  while (std::getline(stats, line)) {
    if (std::regex_search(line, match, header)) {
      current = match[1];
      maps[current].width = std::stoi(match[2]);
      maps[current].height = std::stoi(match[3]);
    } else if (!current.empty() && std::regex_search(line, match, counts)) {
      maps[current].occupied = std::stoul(match[1]);
      maps[current].free = std::stoul(match[2]);
      maps[current].unknown = std::stoul(match[3]);
    }
  }
  return maps;
}

// A ROS map folder with a 5 x 1 grey PGM of the given levels and a YAML whose
// lines follow `image:`.
struct RosFixture {
  TempDir dir;
  std::filesystem::path yaml = dir / "map.yaml";

  void write(const std::string& pixels, const std::string& keys) {
    test::writeBytes(dir / "map.pgm", "P5 " + std::to_string(pixels.size()) + " 1 255\n" + pixels);
    test::writeBytes(yaml, "image: map.pgm\n" + keys);
  }
  std::string error() const {
    return parseErrorOf([&] { readRosMap(yaml); });
  }
};

constexpr const char* kDefaultKeys =
    "resolution: 0.05\norigin: [1.5, -2, 0.25]\nnegate: 0\noccupied_thresh: 0.65\n"
    "free_thresh: 0.196\n";

TEST(RosMap, EveryPublicMapMatchesTheCountsInStats) {
  const auto expected = readStats();
  std::set<std::string> seen;
  for (const auto& entry : std::filesystem::directory_iterator(test::dataDir() / "rosmaps")) {
    if (entry.path().extension() != ".yaml") continue;
    const std::string name = entry.path().filename().string();
    SCOPED_TRACE(name);
    ASSERT_EQ(expected.count(name), 1u) << "not in STATS.txt";
    seen.insert(name);
    const ExpectedMap& stats = expected.at(name);
    const MapFile map = readRosMap(entry.path());
    EXPECT_EQ(map.cells.width(), stats.width);
    EXPECT_EQ(map.cells.height(), stats.height);
    const auto counts = test::countStates(map.cells);
    EXPECT_EQ(counts[0], stats.free);
    EXPECT_EQ(counts[1], stats.occupied);
    EXPECT_EQ(counts[2], stats.unknown);
  }
  EXPECT_EQ(seen.size(), expected.size());
  EXPECT_EQ(seen.size(), 6u);
}

TEST(RosMap, ReadsTheMetadata) {
  const MapFile depot = readRosMap(test::dataDir() / "rosmaps" / "depot.yaml");
  EXPECT_EQ(depot.ros.image, "depot.pgm");
  EXPECT_DOUBLE_EQ(depot.ros.resolution, 0.05);
  EXPECT_EQ(depot.ros.origin, (std::array<double, 3>{0, 0, 0}));
  EXPECT_FALSE(depot.ros.negate);
  EXPECT_DOUBLE_EQ(depot.ros.occupied_thresh, 0.65);
  EXPECT_DOUBLE_EQ(depot.ros.free_thresh, 0.25);
  EXPECT_EQ(depot.ros.mode, RosMode::Trinary);
  const MapFile basement = readRosMap(test::dataDir() / "rosmaps" / "basement_fixed.map.yaml");
  EXPECT_EQ(basement.ros.origin, (std::array<double, 3>{25.9, 48.5, 3.14}));
  EXPECT_DOUBLE_EQ(basement.ros.resolution, 0.0504);
}

TEST(RosMap, ImageRowZeroIsTheTopRow) {
  RosFixture map;
  test::writeBytes(map.dir / "map.pgm", "P5 2 2 255\n"s + "\x00\xfe\xfe\xfe"s);
  test::writeBytes(map.yaml, "image: map.pgm\n"s + kDefaultKeys);
  EXPECT_EQ(readRosMap(map.yaml).cells, test::gridFromAscii({"#.", ".."}));
}

// 0.2 = 51 / 255 and 0.6 = 153 / 255 exactly, so levels 204 and 102 sit on the
// thresholds and must read Unknown under map_server's strict comparisons.
TEST(RosMap, ThresholdsAreStrict) {
  RosFixture map;
  const std::string levels = "\x65\x66\xcc\xcd\xff"s;  // 101 102 204 205 255
  const std::string thresholds = "occupied_thresh: 0.6\nfree_thresh: 0.2\n";
  map.write(levels, "resolution: 1\norigin: [0, 0, 0]\nnegate: 0\n" + thresholds);
  EXPECT_EQ(readRosMap(map.yaml).cells, test::gridFromAscii({"#??.."}));
  // Negated: p = v / 255, so dark is free.
  map.write("\x00\x33\x34\x99\x9a"s, "resolution: 1\norigin: [0, 0, 0]\nnegate: 1\n" + thresholds);
  EXPECT_EQ(readRosMap(map.yaml).cells, test::gridFromAscii({".???#"}));
  map.write(levels, "resolution: 1\norigin: [0, 0, 0]\nnegate: true\n" + thresholds);
  EXPECT_EQ(readRosMap(map.yaml).cells, test::gridFromAscii({"??###"}));
}

// map_server thresholds the exact channel average: (205 + 205 + 206) / 3 =
// 205.33 is free under free_thresh 0.196 although its rounded grey 205 is not.
TEST(RosMap, ColourPixelsAreAveragedExactlyBeforeThresholding) {
  RosFixture map;
  test::writeBytes(map.dir / "map.png", test::makePng(2, 1, 8, 2, {"\xcd\xcd\xce\xcd\xcd\xcd"s}));
  test::writeBytes(map.yaml, "image: map.png\n"s + kDefaultKeys);
  EXPECT_EQ(readRosMap(map.yaml).cells, test::gridFromAscii({".?"}));
  EXPECT_EQ(readGreyImage(map.dir / "map.png").values(), (std::vector<std::uint8_t>{205, 205}));
}

TEST(RosMap, ScaleAndRawModes) {
  RosFixture map;
  map.write("\x00\x80\xff"s, kDefaultKeys + "mode: scale\n"s);
  EXPECT_EQ(readRosMap(map.yaml).cells, test::gridFromAscii({"#?."}));
  EXPECT_EQ(readRosMap(map.yaml).ros.mode, RosMode::Scale);
  // Raw values are percent occupied; 255 (map_saver's -1) is unknown.
  map.write("\x00\x0a\x32\x64\xff"s, kDefaultKeys + "mode: raw\n"s);
  EXPECT_EQ(readRosMap(map.yaml).cells, test::gridFromAscii({"..?#?"}));
}

TEST(RosMap, ImagePathIsRelativeToTheYaml) {
  TempDir dir;
  std::filesystem::create_directories(dir / "maps" / "images");
  test::writeBytes(dir / "maps" / "images" / "m.pgm", "P2 1 1 255\n0\n");
  test::writeBytes(dir / "maps" / "m.yaml", "image: images/m.pgm\n"s + kDefaultKeys);
  EXPECT_EQ(readRosMap(dir / "maps" / "m.yaml").cells, test::gridFromAscii({"#"}));
  EXPECT_EQ(readMap(dir / "maps" / "m.yaml").ros.image, "images/m.pgm");
}

TEST(RosMap, WriteThenReadGivesTheSameGridAndMetadata) {
  TempDir dir;
  const auto grid = test::gridFromAscii({"#.?.", "??..", "####"});
  RosMetadata ros;
  ros.resolution = 0.025;
  ros.origin = {-3.5, 12.25, 1.0};
  ros.negate = true;  // ignored by the writer, which always writes negate 0
  writeRosMap(dir / "office.yaml", grid, ros);
  EXPECT_EQ(test::listFolder(dir.path()), (std::vector<std::string>{"office.pgm", "office.yaml"}));
  EXPECT_EQ(test::readBytes(dir / "office.yaml"),
            "image: office.pgm\nmode: trinary\nresolution: 0.025\norigin: [-3.5, 12.25, 1]\n"
            "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  const MapFile back = readRosMap(dir / "office.yaml");
  EXPECT_EQ(back.cells, grid);
  EXPECT_EQ(back.ros.image, "office.pgm");
  EXPECT_EQ(back.ros.resolution, 0.025);
  EXPECT_EQ(back.ros.origin, ros.origin);
  EXPECT_FALSE(back.ros.negate);
}

TEST(RosMap, OutputIsByteIdenticalAndNamedAfterTheYamlStem) {
  TempDir dir;
  const auto grid = test::gridFromAscii({"#.?", "..."});
  writeRosMap(dir / "a.map.yaml", grid);
  std::filesystem::create_directories(dir / "again");
  writeRosMap(dir / "again" / "a.map.yaml", grid);
  for (const std::string name : {"a.map.yaml", "a.map.pgm"}) {
    EXPECT_EQ(test::readBytes(dir / name), test::readBytes(dir / "again" / name)) << name;
  }
  EXPECT_EQ(test::readBytes(dir / "a.map.pgm"), "P5\n3 2\n255\n\x00\xfe\xcd\xfe\xfe\xfe"s);
}

TEST(RosMap, WritingBadMetadataIsAParameterError) {
  TempDir dir;
  RosMetadata ros;
  ros.resolution = 0;
  EXPECT_THROW(writeRosMap(dir / "m.yaml", test::gridFromAscii({"."}), ros), ParameterError);
  ros = {};
  ros.origin[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(writeRosMap(dir / "m.yaml", test::gridFromAscii({"."}), ros), ParameterError);
  EXPECT_TRUE(test::listFolder(dir.path()).empty());
}

TEST(RosMap, MissingImageNamesTheYamlLine) {
  RosFixture map;
  test::writeBytes(map.yaml, "resolution: 0.05\nimage: nothing.pgm\n"s + "origin: [0, 0, 0]\n" +
                                 "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  EXPECT_TRUE(contains(map.error(), "map.yaml:2: image 'nothing.pgm' not found (looked for "));
}

TEST(RosMap, MissingRequiredKeysAreNamed) {
  RosFixture map;
  const std::vector<std::string> lines = {"image: map.pgm",        "resolution: 0.05",
                                          "origin: [0, 0, 0]",     "negate: 0",
                                          "occupied_thresh: 0.65", "free_thresh: 0.196"};
  test::writeBytes(map.dir / "map.pgm", "P2 1 1 255\n0\n");
  for (std::size_t skip = 0; skip < lines.size(); ++skip) {
    std::string yaml;
    for (std::size_t i = 0; i < lines.size(); ++i) {
      if (i != skip) yaml += lines[i] + "\n";
    }
    test::writeBytes(map.yaml, yaml);
    const std::string key = lines[skip].substr(0, lines[skip].find(':'));
    EXPECT_TRUE(contains(map.error(), "map.yaml:1: missing required key '" + key + "'"));
  }
}

TEST(RosMap, BadValuesNameTheLineAndWhatWasExpected) {
  RosFixture map;
  const auto errorFor = [&](const std::string& keys) {
    map.write("\x00"s, keys);
    return map.error();
  };
  const std::string rest =
      "origin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  EXPECT_TRUE(contains(errorFor("resolution: fast\n" + rest),
                       "map.yaml:2: expected a number for resolution, got 'fast'"));
  EXPECT_TRUE(contains(errorFor("resolution: -1\n" + rest),
                       "map.yaml:2: expected resolution > 0 [m / cell]"));
  EXPECT_TRUE(contains(errorFor("resolution: .nan\n" + rest),
                       "map.yaml:2: expected a number for resolution, got '.nan'"));
  EXPECT_TRUE(contains(
      errorFor(
          "resolution: 1\norigin: [0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.1\n"),
      "map.yaml:3: expected 'origin: [x, y, yaw]' with 3 numbers"));
  EXPECT_TRUE(contains(errorFor("resolution: 1\norigin: [0, north, 0]\nnegate: 0\n"
                                "occupied_thresh: 0.65\nfree_thresh: 0.1\n"),
                       "map.yaml:3: expected a number for origin[1], got 'north'"));
  EXPECT_TRUE(contains(errorFor("resolution: 1\norigin: [0, 0, 0]\nnegate: 2\n"
                                "occupied_thresh: 0.65\nfree_thresh: 0.1\n"),
                       "map.yaml:4: expected 'negate: 0' or 'negate: 1', got '2'"));
  EXPECT_TRUE(contains(errorFor("resolution: 1\norigin: [0, 0, 0]\nnegate: 0\n"
                                "occupied_thresh: 1.5\nfree_thresh: 0.1\n"),
                       "map.yaml:5: expected occupied_thresh in [0, 1], got 1.5"));
  EXPECT_TRUE(contains(errorFor("resolution: 1\norigin: [0, 0, 0]\nnegate: 0\n"
                                "occupied_thresh: 0.5\nfree_thresh: 0.7\n"),
                       "map.yaml:6: expected free_thresh <= occupied_thresh (0.5), got 0.7"));
  EXPECT_TRUE(contains(errorFor(kDefaultKeys + "mode: fancy\n"s),
                       "map.yaml:7: expected mode trinary, scale or raw, got 'fancy'"));
  EXPECT_TRUE(contains(errorFor("resolution: [1, 2]\n" + rest),
                       "map.yaml:2: expected a number for resolution, got 'a non-scalar value'"));
}

TEST(RosMap, MalformedYamlIsAParseError) {
  RosFixture map;
  test::writeBytes(map.yaml, "image: map.pgm\nresolution: [0.05\norigin: 3\n");
  EXPECT_TRUE(contains(map.error(), "map.yaml:"));
  EXPECT_TRUE(contains(map.error(), "invalid YAML: "));
  test::writeBytes(map.yaml, "- image\n- resolution\n");
  EXPECT_TRUE(contains(map.error(), "map.yaml:1: expected a YAML mapping with the keys image"));
  test::writeBytes(map.yaml, "");
  EXPECT_TRUE(contains(map.error(), "map.yaml:1: expected a YAML mapping"));
}

TEST(RosMap, BadImageContentNamesTheImage) {
  RosFixture map;
  test::writeBytes(map.dir / "map.pgm", "P5 4 4 255\n..");
  test::writeBytes(map.yaml, "image: map.pgm\n"s + kDefaultKeys);
  EXPECT_TRUE(contains(map.error(), "map.pgm: byte 11: truncated raster"));
}

TEST(RosMap, MissingYamlIsAParseError) {
  TempDir dir;
  EXPECT_TRUE(
      contains(parseErrorOf([&] { readRosMap(dir / "gone.yaml"); }), "gone.yaml: file not found"));
}

}  // namespace
}  // namespace scout::io
