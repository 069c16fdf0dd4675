#include <gtest/gtest.h>

#include <cstring>
#include <map>
#include <sstream>
#include <string>

#include "io/io_test_support.hpp"
#include "scout/io/map_file.hpp"

namespace scout::io {
namespace {

using test::contains;
using test::gridFromAscii;
using test::parseErrorOf;
using test::TempDir;

constexpr const char* kSmallMap =
    "type octile\n"
    "height 2\n"
    "width 7\n"
    "map\n"
    ".GS@OTW\n"
    "@OTW.GS\n";

std::string readError(const TempDir& dir, const std::string& text) {
  const auto path = dir / "bad.map";
  test::writeBytes(path, text);
  return parseErrorOf([&] { readMovingAiMap(path); });
}

TEST(MovingAiMap, ReadsEverySymbol) {
  TempDir dir;
  test::writeBytes(dir / "small.map", kSmallMap);
  EXPECT_EQ(readMovingAiMap(dir / "small.map"), gridFromAscii({"...####", "####..."}));
}

TEST(MovingAiMap, CrlfAndMissingFinalNewlineReadLikeLf) {
  TempDir dir;
  test::writeBytes(dir / "crlf.map",
                   "type octile\r\nheight 2\r\nwidth 7\r\nmap\r\n.GS@OTW\r\n@OTW.GS\r\n");
  test::writeBytes(dir / "no_newline.map", std::string(kSmallMap, std::strlen(kSmallMap) - 1));
  test::writeBytes(dir / "blank_tail.map", std::string(kSmallMap) + "\n\r\n  \n");
  const auto expected = gridFromAscii({"...####", "####..."});
  EXPECT_EQ(readMovingAiMap(dir / "crlf.map"), expected);
  EXPECT_EQ(readMovingAiMap(dir / "no_newline.map"), expected);
  EXPECT_EQ(readMovingAiMap(dir / "blank_tail.map"), expected);
}

TEST(MovingAiMap, WritesDotsAndAtsAndReadsBack) {
  TempDir dir;
  const auto grid = gridFromAscii({"..#", "#?.", "..."});
  writeMovingAiMap(dir / "out.map", grid);
  EXPECT_EQ(test::readBytes(dir / "out.map"),
            "type octile\nheight 3\nwidth 3\nmap\n..@\n@@.\n...\n");
  // Moving AI has no unknown: it is written blocked, as a truth map reads it.
  EXPECT_EQ(readMovingAiMap(dir / "out.map"), toTruth(grid));
  EXPECT_EQ(test::listFolder(dir.path()), std::vector<std::string>{"out.map"});
}

TEST(MovingAiMap, RefusesToWriteAnEmptyGrid) {
  TempDir dir;
  EXPECT_THROW(writeMovingAiMap(dir / "empty.map", Grid<CellState>{}), ParameterError);
  EXPECT_TRUE(test::listFolder(dir.path()).empty());
}

// Passable counts ('.' 'G' 'S') per public map, counted independently with tr.
TEST(MovingAiMap, EveryPublicMapReadsWithItsHeaderSizeAndCellCounts) {
  const std::map<std::string, std::size_t> free_cells = {
      {"8room_000.map", 206642},    {"AR0500SR.map", 29160},       {"Berlin_0_256.map", 48147},
      {"arena.map", 2054},          {"lak507d.map", 4360},         {"maze-32-32-2.map", 666},
      {"maze512-32-9.map", 253792}, {"random-64-64-20.map", 3270}, {"random512-20-0.map", 209281}};
  std::size_t maps = 0;
  for (const auto& entry : std::filesystem::directory_iterator(test::dataDir() / "movingai")) {
    if (entry.path().extension() != ".map") continue;
    ++maps;
    const std::string name = entry.path().filename().string();
    SCOPED_TRACE(name);
    std::istringstream header(test::readBytes(entry.path()));
    std::string word;
    int height = 0;
    int width = 0;
    header >> word >> word >> word >> height >> word >> width;
    const Grid<CellState> grid = readMovingAiMap(entry.path());
    EXPECT_EQ(grid.height(), height);
    EXPECT_EQ(grid.width(), width);
    ASSERT_TRUE(free_cells.count(name) == 1);
    const auto counts = test::countStates(grid);
    EXPECT_EQ(counts[0], free_cells.at(name));
    EXPECT_EQ(counts[1], grid.size() - free_cells.at(name));
  }
  EXPECT_EQ(maps, free_cells.size());
}

TEST(MovingAiMap, RowShorterThanWidthNamesLineAndWidth) {
  TempDir dir;
  const std::string message =
      readError(dir, "type octile\nheight 2\nwidth 7\nmap\n.......\n......\n");
  EXPECT_TRUE(contains(message, "bad.map:6: map row has 6 characters, expected 7 (the width)"));
}

TEST(MovingAiMap, RowLongerThanWidthIsAnError) {
  TempDir dir;
  EXPECT_TRUE(contains(readError(dir, "type octile\nheight 1\nwidth 2\nmap\n...\n"),
                       "bad.map:5: map row has 3 characters, expected 2 (the width)"));
}

TEST(MovingAiMap, FewerRowsThanHeightNamesTheMissingLine) {
  TempDir dir;
  EXPECT_TRUE(contains(readError(dir, "type octile\nheight 3\nwidth 2\nmap\n..\n..\n"),
                       "bad.map:7: expected 3 map rows (the height), found only 2"));
}

TEST(MovingAiMap, MoreRowsThanHeightIsAnError) {
  TempDir dir;
  EXPECT_TRUE(contains(readError(dir, "type octile\nheight 1\nwidth 2\nmap\n..\n@@\n"),
                       "bad.map:6: unexpected content after the 1 map rows (the height): '@@'"));
}

TEST(MovingAiMap, NonNumericOrNonPositiveSizesAreErrors) {
  TempDir dir;
  for (const std::string height : {"abc", "-3", "0", "12x", "", "1 2", "1.5"}) {
    SCOPED_TRACE(height);
    const std::string message =
        readError(dir, "type octile\nheight " + height + "\nwidth 2\nmap\n..\n");
    EXPECT_TRUE(contains(message,
                         "bad.map:2: expected 'height N' with N a positive integer, got "
                         "'height " +
                             height + "'"));
  }
  EXPECT_TRUE(contains(readError(dir, "type octile\nheight 1\nwidth two\nmap\n..\n"),
                       "bad.map:3: expected 'width N' with N a positive integer, got "
                       "'width two'"));
}

TEST(MovingAiMap, WrongHeaderLinesAreErrors) {
  TempDir dir;
  EXPECT_TRUE(contains(readError(dir, "type tile\nheight 1\nwidth 2\nmap\n..\n"),
                       "bad.map:1: expected 'type octile', got 'type tile'"));
  EXPECT_TRUE(contains(readError(dir, "type octile\nwidth 2\nheight 1\nmap\n..\n"),
                       "bad.map:2: expected 'height N'"));
  EXPECT_TRUE(contains(readError(dir, "type octile\nheight 1\nwidth 2\nmaps\n..\n"),
                       "bad.map:4: expected 'map', got 'maps'"));
  EXPECT_TRUE(contains(readError(dir, ""),
                       "bad.map:1: expected 'type octile', found the end "
                       "of the file"));
  EXPECT_TRUE(contains(readError(dir, "type octile\nheight 1\n"),
                       "bad.map:3: expected 'width N' with N a positive integer, found the end "
                       "of the file"));
}

TEST(MovingAiMap, OversizedHeaderFailsBeforeAllocating) {
  TempDir dir;
  EXPECT_TRUE(contains(readError(dir, "type octile\nheight 999999999\nwidth 512\nmap\n..\n"),
                       "bad.map:3: width 512 x height 999999999 cells exceeds the limit of "
                       "268435456 cells"));
  // Each size fits the cap but their product does not.
  EXPECT_TRUE(contains(readError(dir, "type octile\nheight 100000\nwidth 100000\nmap\n..\n"),
                       "bad.map:3: width 100000 x height 100000 = 10000000000 cells exceeds"));
  // Within the cap, the rows present are what counts: nothing is trusted.
  EXPECT_TRUE(contains(readError(dir, "type octile\nheight 16000\nwidth 16000\nmap\n..\n"),
                       "bad.map:5: map row has 2 characters, expected 16000 (the width)"));
  EXPECT_TRUE(
      contains(readError(dir, "type octile\nheight 99999999999999999999999\nwidth 2\nmap\n"),
               "bad.map:2: expected 'height N' with N a positive integer"));
}

TEST(MovingAiMap, UnexpectedCharacterNamesLineAndColumn) {
  TempDir dir;
  EXPECT_TRUE(contains(readError(dir, "type octile\nheight 2\nwidth 4\nmap\n....\n..x.\n"),
                       "bad.map:6: column 3: unexpected character 'x', expected one of . G S "
                       "(passable) or @ O T W (blocked)"));
  EXPECT_TRUE(contains(readError(dir, "type octile\nheight 1\nwidth 2\nmap\n.\t\n"),
                       "bad.map:5: column 2: unexpected character '\\x09'"));
}

TEST(MovingAiMap, MissingFileIsAParseError) {
  TempDir dir;
  EXPECT_TRUE(contains(parseErrorOf([&] { readMovingAiMap(dir / "absent.map"); }),
                       "absent.map: file not found"));
}

}  // namespace
}  // namespace scout::io
