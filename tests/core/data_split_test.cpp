#include "scout/core/data_split.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>

#include "scout/core/error.hpp"

namespace scout {
namespace {

TEST(DataSplit, Fnv1aHasTheReferenceValues) {
  // The FNV-1a 64 test vectors of its authors (isthe.com/chongo/tech/comp/fnv).
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ULL);
}

TEST(DataSplit, ThePartFollowsFromTheNameAlone) {
  EXPECT_EQ(fileSplitOf("144.png"), FileSplit::Evaluation);  // h mod 10 = 9
  EXPECT_EQ(fileSplitOf("144.png"), fileSplitOf("144.png"));
  EXPECT_NE(fileSplitOf("1.png"), FileSplit::All);
  EXPECT_TRUE(inFileSplit("anything.png", FileSplit::All));
  EXPECT_TRUE(inFileSplit("144.png", FileSplit::Evaluation));
  EXPECT_FALSE(inFileSplit("144.png", FileSplit::Training));
}

TEST(DataSplit, DungeonMapsSplitSevenTwoOne) {
  const std::filesystem::path folder = std::filesystem::path(SCOUT_DATA_DIR) / "dungeon/train";
  std::map<FileSplit, int> counts;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    ++counts[fileSplitOf(entry.path().filename().string())];
  }
  EXPECT_EQ(counts[FileSplit::Training], 806);
  EXPECT_EQ(counts[FileSplit::Development], 221);
  EXPECT_EQ(counts[FileSplit::Evaluation], 106);
}

TEST(DataSplit, NamesRoundTripAndABadOneNamesTheParameter) {
  for (const FileSplit s :
       {FileSplit::All, FileSplit::Training, FileSplit::Development, FileSplit::Evaluation}) {
    EXPECT_EQ(parseFileSplit(toString(s)), s);
  }
  try {
    parseFileSplit("test", "map_sets[0].split");
    FAIL();
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.name(), "map_sets[0].split");
  }
}

}  // namespace
}  // namespace scout
