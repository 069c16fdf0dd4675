#include "scout/io/map_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "io/io_test_support.hpp"

namespace scout::io {
namespace {

using test::contains;
using test::gridFromAscii;
using test::parseErrorOf;
using test::TempDir;

const Grid<CellState>& truthGrid() {
  static const Grid<CellState> grid = gridFromAscii({"#####", "#..##", "#...#", "#####"});
  return grid;
}

TEST(MapFile, ToTruthTurnsUnknownIntoOccupied) {
  EXPECT_EQ(toTruth(gridFromAscii({"?.#", ".??"})), gridFromAscii({"#.#", ".##"}));
  EXPECT_EQ(toTruth(Grid<CellState>{}), Grid<CellState>{});
}

TEST(MapFile, GreyLevelsAreMapSaverLevels) {
  const Grid<std::uint8_t> grey = toGreyLevels(gridFromAscii({"#.?"}));
  EXPECT_EQ(grey.values(), (std::vector<std::uint8_t>{0, 254, 205}));
}

TEST(MapFile, EveryFormatRoundTripsATruthMap) {
  TempDir dir;
  for (const std::string name : {"m.map", "m.pgm", "m.png", "m.yaml", "n.yml", "UPPER.PGM"}) {
    SCOPED_TRACE(name);
    writeMap(dir / name, truthGrid());
    EXPECT_EQ(readMap(dir / name).cells, truthGrid());
    EXPECT_EQ(readTruthMap(dir / name), truthGrid());
  }
}

TEST(MapFile, OnlyYamlKeepsUnknown) {
  TempDir dir;
  const auto belief = gridFromAscii({"#?.", "??."});
  writeMap(dir / "b.yaml", belief);
  EXPECT_EQ(readMap(dir / "b.yaml").cells, belief);
  EXPECT_EQ(readTruthMap(dir / "b.yaml"), toTruth(belief));
  writeMap(dir / "b.map", belief);
  EXPECT_EQ(readMap(dir / "b.map").cells, toTruth(belief));
  // A plain image stores Unknown as grey 205, which the plain-image rule reads free.
  writeMap(dir / "b.png", belief);
  EXPECT_EQ(readMap(dir / "b.png").cells, gridFromAscii({"#..", "..."}));
}

TEST(MapFile, WritesAreByteIdentical) {
  TempDir dir;
  std::filesystem::create_directories(dir / "again");
  RosMetadata ros;
  ros.resolution = 0.1;
  for (const std::string name : {"m.map", "m.pgm", "m.png", "m.yaml"}) {
    writeMap(dir / name, truthGrid(), ros);
    writeMap(dir / "again" / name, truthGrid(), ros);
    EXPECT_EQ(test::readBytes(dir / name), test::readBytes(dir / "again" / name)) << name;
  }
}

TEST(MapFile, ReadMapKeepsRosMetadataAndDefaultsItElsewhere) {
  TempDir dir;
  RosMetadata ros;
  ros.resolution = 0.2;
  ros.origin = {1, 2, 3};
  writeMap(dir / "m.yaml", truthGrid(), ros);
  EXPECT_EQ(readMap(dir / "m.yaml").ros.origin, ros.origin);
  EXPECT_EQ(readMap(dir / "m.yaml").ros.resolution, 0.2);
  writeMap(dir / "m.map", truthGrid(), ros);
  EXPECT_EQ(readMap(dir / "m.map").ros.resolution, RosMetadata{}.resolution);
}

TEST(MapFile, TruthMapOfWillowTreatsItsGreyWallsAsBlocked) {
  const auto path = test::dataDir() / "rosmaps" / "willow-2010-02-18-0.10.yaml";
  const auto counts = test::countStates(readTruthMap(path));
  EXPECT_EQ(counts[0], 109207u);
  EXPECT_EQ(counts[1], 544u + 234377u);
  EXPECT_EQ(counts[2], 0u);
}

TEST(MapFile, ReadsThePublicMapsOfEveryFormat) {
  EXPECT_EQ(readMap(test::dataDir() / "movingai" / "arena.map").cells.width(), 49);
  EXPECT_EQ(readMap(test::dataDir() / "rosmaps" / "levine.yaml").cells.width(), 2048);
  EXPECT_EQ(readMap(test::dataDir() / "rosmaps" / "depot.pgm").cells.width(), 604);
  EXPECT_EQ(readMap(test::dataDir() / "rosmaps" / "levine.png").cells.height(), 2048);
}

TEST(MapFile, UnknownExtensionIsAnError) {
  TempDir dir;
  test::writeBytes(dir / "m.txt", "type octile\n");
  EXPECT_TRUE(contains(parseErrorOf([&] { readMap(dir / "m.txt"); }),
                       "m.txt: unknown map file extension '.txt': expected .map, .yaml, .yml, "
                       ".pgm, .png or .json"));
  EXPECT_TRUE(contains(parseErrorOf([&] { readMap(dir / "noextension"); }),
                       "unknown map file extension ''"));
  EXPECT_THROW(writeMap(dir / "m.jpg", truthGrid()), ParameterError);
  EXPECT_EQ(test::listFolder(dir.path()), std::vector<std::string>{"m.txt"});
}

TEST(MapFile, MissingFileIsAnErrorForEveryFormat) {
  TempDir dir;
  for (const std::string name : {"gone.map", "gone.yaml", "gone.pgm", "gone.png"}) {
    EXPECT_TRUE(contains(parseErrorOf([&] { readMap(dir / name); }),
                         (dir / name).string() + ": file not found"));
  }
  std::filesystem::create_directories(dir / "folder.map");
  EXPECT_TRUE(contains(parseErrorOf([&] { readMap(dir / "folder.map"); }),
                       "folder.map: not a regular file"));
}

TEST(MapFile, FailedWriteLeavesNoFileBehind) {
  TempDir dir;
  // The folder does not exist: the temporary file cannot be created.
  EXPECT_THROW(writeMap(dir / "no" / "such" / "m.map", truthGrid()), Error);
  EXPECT_FALSE(std::filesystem::exists(dir / "no"));
  // The target is a non-empty folder: the rename fails and the temporary goes.
  std::filesystem::create_directories(dir / "taken.pgm" / "inside");
  EXPECT_THROW(writeMap(dir / "taken.pgm", truthGrid()), Error);
  EXPECT_TRUE(std::filesystem::is_directory(dir / "taken.pgm" / "inside"));
  EXPECT_EQ(test::listFolder(dir.path()), std::vector<std::string>{"taken.pgm"});
}

TEST(MapFile, OverwriteReplacesTheWholeFile) {
  TempDir dir;
  test::writeBytes(dir / "m.map", std::string(10000, 'x'));
  writeMap(dir / "m.map", truthGrid());
  EXPECT_EQ(readMap(dir / "m.map").cells, truthGrid());
  EXPECT_EQ(test::listFolder(dir.path()), std::vector<std::string>{"m.map"});
}

}  // namespace
}  // namespace scout::io
