#include "scout/experiment/store.hpp"

#include <gtest/gtest.h>

#include "experiment_test_support.hpp"
#include "scout/core/error.hpp"
#include "scout/core/random.hpp"
#include "scout/experiment/merge.hpp"

namespace scout::experiment {
namespace {

using testing::TempFolder;
namespace fs = std::filesystem;

TEST(StoreTest, CurveCodecRoundTrips) {
  Rng rng(3);
  std::vector<std::uint32_t> curve;
  std::uint32_t v = 0;
  for (int i = 0; i < 5000; ++i) {
    v += static_cast<std::uint32_t>(rng.uniformInt(0, i % 100 == 0 ? 100000 : 12));
    curve.push_back(v);
  }
  const std::string bytes = encodeCurve(curve);
  EXPECT_LT(bytes.size(), curve.size() * 2);  // about a byte a step
  EXPECT_EQ(decodeCurve(bytes), curve);
  EXPECT_TRUE(decodeCurve(encodeCurve({})).empty());
  EXPECT_EQ(decodeCurve(encodeCurve({0xFFFFFFFFu})), std::vector<std::uint32_t>{0xFFFFFFFFu});
  EXPECT_THROW(decodeCurve(std::string("\x80", 1)), Error);  // truncated varint
}

// A store with two hand-made jobs.
struct Fixture {
  std::vector<Job> jobs;
  EpisodeRecord record;
  Fixture() {
    for (int e = 0; e < 2; ++e) {
      Job j;
      j.key = "s/10x10/0/p/" + std::to_string(e);
      j.map_set = "s";
      j.map_group = "10x10";
      j.planner = "p";
      j.episode = e;
      j.map_seed = 18446744073709551615ULL;  // the largest seed survives as TEXT
      j.episode_seed = 42 + static_cast<std::uint64_t>(e);
      j.params = "{\"e\":" + std::to_string(e) + "}";
      jobs.push_back(j);
    }
    record.success = true;
    record.steps = 3;
    record.decisions = 2;
    record.coverable = 10;
    record.reachable = 6;
    record.covered = {4, 6, 9, 10};
    record.steps_to = {2, 3, 3, 3};
    record.wall_time_s = 0.001;
  }
  void initialize(ResultStore& store) const {
    StoreMeta meta;
    meta.planners = {"p"};
    meta.map_sets = {"s"};
    store.initialize(jobs, meta);
  }
};

TEST(StoreTest, InsertReadBackAndRefuseDuplicates) {
  TempFolder dir;
  const Fixture f;
  ResultStore store(dir / "r.sqlite", ResultStore::Mode::Create);
  EXPECT_FALSE(store.initialized());
  f.initialize(store);
  EXPECT_TRUE(store.initialized());
  EXPECT_EQ(store.fingerprint().size(), 16u);
  EXPECT_TRUE(store.insert(f.jobs[0], 10, 10, Cell{1, 2}, f.record));
  EXPECT_FALSE(store.insert(f.jobs[0], 10, 10, Cell{1, 2}, f.record));  // never a duplicate
  EXPECT_EQ(store.resultCount(), 1u);
  const std::vector<ResultRow> rows = store.results();
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].job_key, f.jobs[0].key);
  EXPECT_EQ(rows[0].map_seed, 18446744073709551615ULL);
  EXPECT_EQ(rows[0].start, (Cell{1, 2}));
  EXPECT_EQ(rows[0].covered, f.record.covered);
  EXPECT_EQ(rows[0].steps_to, f.record.steps_to);
  EXPECT_FALSE(rows[0].finished_at.empty());
  // A job that is not in the job list cannot get a row (foreign key).
  Job stray = f.jobs[0];
  stray.key = "s/10x10/9/p/0";
  EXPECT_THROW(store.insert(stray, 10, 10, Cell{1, 2}, f.record), Error);
}

TEST(StoreTest, MergeCopiesRowsAndRefusesConflicts) {
  TempFolder dir;
  const Fixture f;
  for (const char* name : {"a.sqlite", "b.sqlite", "c.sqlite"}) {
    ResultStore s(dir / name, ResultStore::Mode::Create);
    f.initialize(s);
  }
  {
    ResultStore a(dir / "a.sqlite", ResultStore::Mode::Existing);
    a.insert(f.jobs[0], 10, 10, Cell{1, 2}, f.record);
    ResultStore b(dir / "b.sqlite", ResultStore::Mode::Existing);
    b.insert(f.jobs[0], 10, 10, Cell{1, 2}, f.record);  // identical duplicate
    b.insert(f.jobs[1], 10, 10, Cell{1, 2}, f.record);
    EpisodeRecord other = f.record;
    other.steps = 4;
    ResultStore c(dir / "c.sqlite", ResultStore::Mode::Existing);
    c.insert(f.jobs[1], 10, 10, Cell{1, 2}, other);  // conflicts with b
  }
  const MergeSummary ok = mergeDatabases(dir / "out.sqlite", {dir / "a.sqlite", dir / "b.sqlite"});
  EXPECT_EQ(ok.added, 2u);
  EXPECT_EQ(ok.identical, 1u);
  EXPECT_EQ(ok.results, 2u);

  try {
    mergeDatabases(dir / "out.sqlite", {dir / "c.sqlite"});
    FAIL() << "a conflicting duplicate was merged";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("conflicting results for job s/10x10/0/p/1"),
              std::string::npos)
        << e.what();
  }
  // The refused merge changed nothing, and a new output is not left behind.
  EXPECT_EQ(ResultStore(dir / "out.sqlite", ResultStore::Mode::ReadOnly).resultCount(), 2u);
  EXPECT_THROW(mergeDatabases(dir / "new.sqlite", {dir / "b.sqlite", dir / "c.sqlite"}), Error);
  EXPECT_FALSE(fs::exists(dir / "new.sqlite"));

  // Another job list is refused.
  {
    Fixture g;
    g.jobs[0].params = "{\"e\":7}";
    ResultStore d(dir / "d.sqlite", ResultStore::Mode::Create);
    g.initialize(d);
  }
  try {
    mergeDatabases(dir / "out.sqlite", {dir / "d.sqlite"});
    FAIL() << "a database of another job list was merged";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("another job list"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace scout::experiment
