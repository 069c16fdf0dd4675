// The research protocol's seed ranges: the file's reader, its errors, and the
// refusal of seeds that are not for training.
#include "scout/experiment/seed_ranges.hpp"

#include <gtest/gtest.h>

#include "experiment_test_support.hpp"
#include "scout/core/error.hpp"

namespace scout::experiment {
namespace {

using testing::TempFolder;
using testing::writeFile;

std::string failureOf(const std::string& text) {
  TempFolder dir;
  writeFile(dir / "ranges.toml", text);
  try {
    loadSeedRanges(dir / "ranges.toml");
  } catch (const ParseError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no ParseError for:\n" << text;
  return "";
}

TEST(SeedRanges, ReadsRangesAndRefusesAllButTraining) {
  TempFolder dir;
  writeFile(dir / "ranges.toml",
            "[[ranges]]\nname = \"train\"\nrole = \"training\"\nfirst = 100\ncount = 10\n"
            "[[ranges]]\nname = \"dev\"\nrole = \"development\"\nfirst = 200\ncount = 3\n"
            "[[ranges]]\nname = \"old\"\nrole = \"retired\"\nfirst = 300\n");
  const std::vector<SeedRange> ranges = loadSeedRanges(dir / "ranges.toml");
  ASSERT_EQ(ranges.size(), 3u);
  EXPECT_EQ(ranges[1].role, SeedRole::Development);
  EXPECT_EQ(ranges[2].count, 1u);
  EXPECT_NO_THROW(refuseUntrainableSeed(105, ranges));  // training
  EXPECT_NO_THROW(refuseUntrainableSeed(203, ranges));  // just past dev
  EXPECT_NO_THROW(refuseUntrainableSeed(7, ranges));    // in no range
  for (const std::uint64_t seed : {200, 202, 300}) {
    try {
      refuseUntrainableSeed(seed, ranges, "--base-seed");
      ADD_FAILURE() << seed << " was not refused";
    } catch (const ParameterError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("--base-seed"), std::string::npos) << what;
      EXPECT_NE(what.find("200 .. 202, 300"), std::string::npos) << what;
    }
  }
}

TEST(SeedRanges, MalformedFilesNameTheKeyAndLine) {
  const std::string base = "[[ranges]]\nname = \"a\"\nrole = \"evaluation\"\nfirst = 10\n";
  EXPECT_NE(failureOf(base + "count = 0\n").find("count"), std::string::npos);
  EXPECT_NE(failureOf("[[ranges]]\nname = \"a\"\nrole = \"test\"\nfirst = 1\n").find("role"),
            std::string::npos);
  EXPECT_NE(failureOf("[[ranges]]\nname = \"a\"\nrole = \"training\"\n").find("first"),
            std::string::npos);
  EXPECT_NE(failureOf(base + "colour = 1\n").find("colour"), std::string::npos);
  const std::string overlap =
      failureOf(base + "count = 5\n[[ranges]]\nname = \"b\"\nrole = \"training\"\nfirst = 14\n");
  EXPECT_NE(overlap.find("overlaps ranges[0]"), std::string::npos) << overlap;
  EXPECT_NE(failureOf("title = 1\n").find("title"), std::string::npos);
}

TEST(SeedRanges, TheShippedFileReads) {
  const std::vector<SeedRange>& ranges = shippedSeedRanges();
  EXPECT_GE(ranges.size(), 10u);
  EXPECT_TRUE(std::any_of(ranges.begin(), ranges.end(),
                          [](const SeedRange& r) { return r.role == SeedRole::Evaluation; }));
}

}  // namespace
}  // namespace scout::experiment
