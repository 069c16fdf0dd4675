#include "scout/search/scenario.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "scout/core/error.hpp"

namespace scout::search {
namespace {

namespace fs = std::filesystem;

class ScenarioTest : public ::testing::Test {
 protected:
  fs::path write(const std::string& name, const std::string& text) {
    const fs::path dir = fs::path(::testing::TempDir()) / "scout_scenario_test";
    fs::create_directories(dir);
    const fs::path path = dir / name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }

  // The ParseError thrown for `text`, which must name the file and `line`.
  void expectError(const std::string& name, const std::string& text, std::size_t line,
                   const std::string& fragment) {
    const fs::path path = write(name, text);
    try {
      (void)readScenarios(path);
      ADD_FAILURE() << "no error for " << name;
    } catch (const ParseError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(path.string() + ":" + std::to_string(line) + ":"), std::string::npos)
          << message;
      EXPECT_NE(message.find(fragment), std::string::npos) << message;
      EXPECT_EQ(e.line(), line);
      EXPECT_EQ(e.file(), path.string());
    }
  }
};

constexpr const char* kHeader = "version 1\n";
constexpr const char* kGood = "3\tmaps/dao/arena.map\t49\t49\t1\t11\t1\t12\t1.5\n";

TEST_F(ScenarioTest, ReadsProblems) {
  const fs::path path =
      write("good.scen",
            std::string(kHeader) + kGood + "0\tarena.map\t49\t49\t48\t0\t0\t48\t67.88225099\n\n\n");
  const auto scenarios = readScenarios(path);
  ASSERT_EQ(scenarios.size(), 2u);
  EXPECT_EQ(scenarios[0].bucket, 3);
  EXPECT_EQ(scenarios[0].map, "maps/dao/arena.map");
  EXPECT_EQ(scenarios[0].width, 49);
  EXPECT_EQ(scenarios[0].height, 49);
  EXPECT_EQ(scenarios[0].start, (Cell{1, 11}));
  EXPECT_EQ(scenarios[0].goal, (Cell{1, 12}));
  EXPECT_EQ(scenarios[0].optimal_length, 1.5);
  EXPECT_EQ(scenarios[0].line, 2u);
  EXPECT_EQ(scenarios[1].start, (Cell{48, 0}));
  EXPECT_DOUBLE_EQ(scenarios[1].optimal_length, 67.88225099);
  EXPECT_EQ(scenarios[1].line, 3u);
}

TEST_F(ScenarioTest, AcceptsVersionOnePointZeroAndCrlf) {
  const fs::path path =
      write("crlf.scen", "version 1.0\r\n3\tm.map\t4\t2\t0\t0\t3\t1\t3.41421\r\n");
  const auto scenarios = readScenarios(path);
  ASSERT_EQ(scenarios.size(), 1u);
  EXPECT_EQ(scenarios[0].goal, (Cell{3, 1}));
  EXPECT_DOUBLE_EQ(scenarios[0].optimal_length, 3.41421);
}

TEST_F(ScenarioTest, HeaderOnlyIsEmpty) {
  EXPECT_TRUE(readScenarios(write("empty_list.scen", kHeader)).empty());
}

TEST_F(ScenarioTest, RejectsABadHeader) {
  expectError("header.scen", std::string("version 2\n") + kGood, 1, "version 1");
  expectError("no_header.scen", kGood, 1, "version 1");
  expectError("empty.scen", "", 1, "version 1");
}

TEST_F(ScenarioTest, RejectsAWrongFieldCount) {
  expectError("fields.scen", std::string(kHeader) + kGood + "3\tarena.map\t49\t49\t1\t11\t1\t12\n",
              3, "got 8");
  expectError("spaces.scen", std::string(kHeader) + "3 arena.map 49 49 1 11 1 12 1.5\n", 2,
              "got 1");
  expectError("extra.scen", std::string(kHeader) + "3\tm.map\t49\t49\t1\t11\t1\t12\t1.5\t7\n", 2,
              "got 10");
}

TEST_F(ScenarioTest, RejectsNonNumericFields) {
  expectError("width.scen", std::string(kHeader) + "3\tm.map\twide\t49\t1\t11\t1\t12\t1.5\n", 2,
              "width");
  expectError("start.scen", std::string(kHeader) + "3\tm.map\t49\t49\t1x\t11\t1\t12\t1.5\n", 2,
              "start x");
  expectError("length.scen", std::string(kHeader) + "3\tm.map\t49\t49\t1\t11\t1\t12\tlong\n", 2,
              "optimal length");
  expectError("nan.scen", std::string(kHeader) + "3\tm.map\t49\t49\t1\t11\t1\t12\tnan\n", 2,
              "optimal length");
  expectError("bucket.scen", std::string(kHeader) + "\tm.map\t49\t49\t1\t11\t1\t12\t1\n", 2,
              "bucket");
}

TEST_F(ScenarioTest, RejectsOutOfRangeValues) {
  expectError("negative.scen",
              std::string(kHeader) + kGood + "3\tm.map\t49\t49\t-1\t11\t1\t12\t1\n", 3,
              "start x = -1");
  expectError("beyond.scen", std::string(kHeader) + "3\tm.map\t49\t49\t1\t11\t1\t49\t1\n", 2,
              "goal y = 49");
  expectError("size.scen", std::string(kHeader) + "3\tm.map\t0\t49\t0\t11\t1\t12\t1\n", 2,
              "not positive");
  expectError("neg_length.scen", std::string(kHeader) + "3\tm.map\t49\t49\t1\t11\t1\t12\t-2\n", 2,
              "negative optimal length");
}

TEST_F(ScenarioTest, RejectsABlankLineBeforeMoreProblems) {
  expectError("gap.scen", std::string(kHeader) + kGood + "\n" + kGood, 4, "blank line 3");
}

TEST_F(ScenarioTest, MissingFile) {
  const fs::path path = fs::path(::testing::TempDir()) / "scout_no_such_file.scen";
  try {
    (void)readScenarios(path);
    ADD_FAILURE() << "no error for a missing file";
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace scout::search
