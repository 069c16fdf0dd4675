#include "scout/learn/dataset.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "scout/core/error.hpp"
#include "scout/learn/state.hpp"
#include "support/temp_dir.hpp"

namespace scout::learn {
namespace {

namespace fs = std::filesystem;

DatasetParams tinyParams() {
  DatasetParams p;
  RandomRectanglesParams g;
  g.width = g.height = 20;
  g.max_obstacle_size = 4;
  p.generator = g;
  p.maps = 3;
  p.d = 16;
  p.every = 3;
  return p;
}

fs::path freshDir(const std::string& name) {
  const fs::path dir = scout::testing::processTempDir() / "dataset" / name;
  fs::remove_all(dir);
  return dir;
}

TEST(Dataset, WritesConsistentArraysAndCard) {
  const fs::path dir = freshDir("basic");
  const DatasetSummary s = generateDataset(tinyParams(), dir);
  EXPECT_EQ(s.maps_generated, 3U);
  EXPECT_GT(s.samples, 30U);
  EXPECT_FALSE(fs::exists(dir / "shards"));
  const Dataset d = loadDataset(dir);
  EXPECT_EQ(d.size(), s.samples);
  EXPECT_EQ(d.states.size(), d.size() * kPackedStateBytes);
  EXPECT_EQ(d.d, 16);
  EXPECT_EQ(d.horizon, 1);
  EXPECT_EQ(d.card_hash.size(), 16U);
  for (std::size_t i = 0; i < d.size(); ++i) {
    ASSERT_TRUE(std::isfinite(d.labels[i]));
    ASSERT_GE(d.labels[i], 0.0F);
    ASSERT_GE(d.map_ids[i], 0);
    ASSERT_LT(d.map_ids[i], 3);
  }
  EXPECT_NE(d.card_text.find("\"base_seed\": 91000001"), std::string::npos);
  EXPECT_NE(d.card_text.find("\"mean\""), std::string::npos);
  // A second run finds it finished.
  EXPECT_TRUE(generateDataset(tinyParams(), dir).already_complete);
}

TEST(Dataset, DoesNotDependOnJobsAndResumes) {
  const fs::path a = freshDir("serial");
  const fs::path b = freshDir("parallel");
  DatasetParams p = tinyParams();
  generateDataset(p, a);
  p.jobs = 3;
  std::size_t calls = 0;
  generateDataset(p, b, [&](const DatasetMapReport&, std::size_t, std::size_t) { ++calls; });
  EXPECT_EQ(calls, 3U);
  const Dataset da = loadDataset(a);
  const Dataset db = loadDataset(b);
  EXPECT_EQ(da.states, db.states);
  EXPECT_EQ(da.labels, db.labels);
  EXPECT_EQ(da.map_ids, db.map_ids);
}

TEST(Dataset, ResumesAnUnfinishedFolder) {
  const fs::path dir = freshDir("resume");
  DatasetParams p = tinyParams();
  // A failing progress callback stops the run after the first map.
  EXPECT_THROW(
      generateDataset(
          p, dir, [](const DatasetMapReport&, std::size_t, std::size_t) { throw Error("stop"); }),
      Error);
  EXPECT_TRUE(fs::exists(dir / "params.json"));
  EXPECT_THROW(loadDataset(dir), ParseError);
  DatasetParams other = p;
  other.d = 20;
  EXPECT_THROW(generateDataset(other, dir), Error);
  const DatasetSummary s = generateDataset(p, dir);
  EXPECT_EQ(s.maps_resumed, 1U);
  EXPECT_EQ(s.maps_generated, 2U);
  const fs::path ref = freshDir("resume_ref");
  generateDataset(p, ref);
  EXPECT_EQ(loadDataset(dir).labels, loadDataset(ref).labels);
}

TEST(Dataset, RejectsBadParameters) {
  DatasetParams p = tinyParams();
  p.maps = 0;
  EXPECT_THROW(generateDataset(p, freshDir("bad")), ParameterError);
  p = tinyParams();
  p.every = 0;
  EXPECT_THROW(p.validate(), ParameterError);
  p = tinyParams();
  p.planner = defaultPlannerConfig("nearest");
  EXPECT_THROW(p.validate(), ParameterError);
}

}  // namespace
}  // namespace scout::learn
