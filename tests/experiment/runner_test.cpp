#include "scout/experiment/runner.hpp"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <set>

#include "experiment_test_support.hpp"
#include "scout/core/error.hpp"
#include "scout/core/random.hpp"
#include "scout/experiment/merge.hpp"
#include "scout/experiment/store.hpp"
#include "scout/grid/start_cell.hpp"
#include "scout/rollout/planner_factory.hpp"

namespace scout::experiment {
namespace {

using testing::expectSameDatabase;
using testing::smallConfig;
using testing::TempFolder;
namespace fs = std::filesystem;

RunOptions options(const fs::path& db, int jobs = 1) {
  RunOptions o;
  o.db = db;
  o.jobs = jobs;
  o.progress = ProgressStyle::None;
  return o;
}

TEST(JobsTest, SeedsKeysAndShards) {
  const ExperimentConfig c = smallConfig(3, 2);
  const std::vector<Job> jobs = expandJobs(c);
  ASSERT_EQ(jobs.size(), 3u * 2u * 2u);
  std::set<std::string> keys;
  for (const Job& j : jobs) {
    keys.insert(j.key);
    // The core's rules (tests/core/seed_rules_test.cpp freezes their values).
    EXPECT_EQ(j.map_seed, generatedMapSeed(7, 30, 30, j.map_index));
    EXPECT_EQ(j.episode_seed, episodeSeed(j.map_seed, j.episode));
  }
  EXPECT_EQ(keys.size(), jobs.size());
  EXPECT_EQ(jobs[0].key, "rect/30x30/0/cu/0");
  // The two planners on one map and episode share the seeds: paired runs.
  EXPECT_EQ(jobs[0].episode_seed, jobs[2].episode_seed);
  EXPECT_EQ(jobs[0].planner, "cu");
  EXPECT_EQ(jobs[2].planner, "var");
  // The per-map start is the one `scout run --seed MAP_SEED` draws.
  const OccupancyGrid map = buildMap(c, jobs[0]);
  EXPECT_EQ(*jobStart(c, jobs[0], map), *drawStartCell(map, startCellSeed(jobs[0].map_seed)));
  // Shards are disjoint and cover every job.
  for (const int k : {1, 2, 3, 7}) {
    std::size_t covered = 0;
    for (const Job& j : jobs) {
      int owners = 0;
      for (int i = 1; i <= k; ++i) owners += inShard(j.key, i, k);
      EXPECT_EQ(owners, 1);
      ++covered;
    }
    EXPECT_EQ(covered, jobs.size());
  }
}

TEST(RunnerTest, ResultsDoNotDependOnThreadsAndResumeSkipsFinishedJobs) {
  TempFolder dir;
  const ExperimentConfig c = smallConfig(3, 2);
  const RunSummary one = runExperiment(c, options(dir / "one.sqlite", 1));
  const RunSummary two = runExperiment(c, options(dir / "two.sqlite", 2));
  EXPECT_EQ(one.ran, 12u);
  EXPECT_EQ(two.ran, 12u);
  expectSameDatabase(dir / "one.sqlite", dir / "two.sqlite");
  const RunSummary again = runExperiment(c, options(dir / "one.sqlite", 2));
  EXPECT_EQ(again.already_done, 12u);
  EXPECT_EQ(again.ran, 0u);
  // Every row is an episode as runEpisode gives it, with the stored seeds.
  const ResultStore store(dir / "one.sqlite", ResultStore::Mode::ReadOnly);
  const std::vector<Job> jobs = expandJobs(c);
  const ResultRow row = store.results().front();
  const Job& job =
      *std::find_if(jobs.begin(), jobs.end(), [&](const Job& j) { return j.key == row.job_key; });
  const OccupancyGrid map = buildMap(c, job);
  const auto planner = makePlanner(c.planners[job.planner_index].config, c.world.sensor);
  const EpisodeRecord r =
      runEpisode(map, *jobStart(c, job, map), *planner, jobEpisodeParams(c, job));
  EXPECT_EQ(row.steps, r.steps);
  EXPECT_EQ(row.covered, r.covered);
  EXPECT_EQ(row.episode_seed, job.episode_seed);
}

TEST(RunnerTest, ShardsMergeIntoTheUnshardedDatabase) {
  TempFolder dir;
  const ExperimentConfig c = smallConfig(3, 2);
  runExperiment(c, options(dir / "all.sqlite", 2));
  std::vector<fs::path> shards;
  std::size_t ran = 0;
  for (int i = 1; i <= 3; ++i) {
    RunOptions o = options(dir / ("shard" + std::to_string(i) + ".sqlite"));
    o.shard_index = i;
    o.shard_count = 3;
    ran += runExperiment(c, o).ran;
    shards.push_back(o.db);
  }
  EXPECT_EQ(ran, 12u);  // disjoint slices that cover the jobs
  const MergeSummary m = mergeDatabases(dir / "merged.sqlite", shards);
  EXPECT_EQ(m.added, 12u);
  EXPECT_EQ(m.identical, 0u);
  expectSameDatabase(dir / "all.sqlite", dir / "merged.sqlite");
  // Merging again adds nothing and finds every row identical.
  const MergeSummary again = mergeDatabases(dir / "merged.sqlite", shards);
  EXPECT_EQ(again.added, 0u);
  EXPECT_EQ(again.identical, 12u);
}

TEST(RunnerTest, ChangedConfigIsRefusedAndExtendAddsOnlyNewJobs) {
  TempFolder dir;
  const fs::path db = dir / "r.sqlite";
  runExperiment(smallConfig(2, 2), options(db));

  // Same planner name, other weight: refused even with --extend.
  RunOptions extend = options(db);
  extend.extend = true;
  for (const RunOptions& o : {options(db), extend}) {
    try {
      runExperiment(smallConfig(2, 2, 10), o);
      FAIL() << "a changed planner was accepted";
    } catch (const Error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("other parameters"), std::string::npos) << what;
      EXPECT_NE(what.find("planner.beta: 12.0 -> 10.0"), std::string::npos) << what;
    }
  }
  // More episodes: refused without --extend, added with it.
  try {
    runExperiment(smallConfig(2, 3), options(db));
    FAIL() << "a config with more jobs was accepted without --extend";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("--extend"), std::string::npos) << e.what();
  }
  const RunSummary added = runExperiment(smallConfig(2, 3), extend);
  EXPECT_EQ(added.jobs_added, 4u);
  EXPECT_EQ(added.ran, 4u);
  EXPECT_EQ(added.already_done, 8u);
  // The extended database equals one made with the larger config directly.
  runExperiment(smallConfig(2, 3), options(dir / "direct.sqlite", 2));
  expectSameDatabase(db, dir / "direct.sqlite");
  // A subset of the jobs is a changed job list too.
  EXPECT_THROW(runExperiment(smallConfig(1, 3), options(db)), Error);
  EXPECT_EQ(runExperiment(smallConfig(1, 3), extend).ran, 0u);
}

TEST(RunnerTest, ABuildWithOtherPlannerBehaviourIsRefused) {
  TempFolder dir;
  const fs::path db = dir / "r.sqlite";
  runExperiment(smallConfig(1, 1), options(db));
  const std::map<std::string, std::string> behaviour = plannerBehaviour(smallConfig(1, 1));
  EXPECT_EQ(ResultStore(db, ResultStore::Mode::ReadOnly).storeMeta().behaviour, behaviour);
  // Pretend the database was made by a build whose planner "var" moved differently.
  {
    sqlite3* handle = nullptr;
    ASSERT_EQ(sqlite3_open(db.c_str(), &handle), SQLITE_OK);
    const std::string var = behaviour.at("var");
    const std::string other = var.substr(0, var.find(':')) + ":0123456789abcdef";
    const std::string sql = "UPDATE meta SET value = '{\"cu\":\"" + behaviour.at("cu") +
                            "\",\"var\":\"" + other + "\"}' WHERE key = 'behaviour'";
    ASSERT_EQ(sqlite3_exec(handle, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK);
    sqlite3_close(handle);
  }
  try {
    runExperiment(smallConfig(1, 1), options(db));
    FAIL() << "a build with other planner behaviour was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("planner var behaves differently"), std::string::npos)
        << e.what();
  }
  RunOptions allow = options(db);
  allow.allow_other_build = true;
  EXPECT_EQ(runExperiment(smallConfig(1, 1), allow).ran, 0u);
}

TEST(RunnerTest, DryRunCreatesNothing) {
  TempFolder dir;
  RunOptions o = options(dir / "r.sqlite");
  o.dry_run = true;
  const RunSummary s = runExperiment(smallConfig(2, 2), o);
  EXPECT_EQ(s.in_shard, 8u);
  EXPECT_EQ(s.ran, 0u);
  EXPECT_FALSE(fs::exists(dir / "r.sqlite"));
}

}  // namespace
}  // namespace scout::experiment
