#include "scout/experiment/store.hpp"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <cmath>
#include <functional>
#include <tuple>

#include "experiment_test_support.hpp"
#include "scout/core/error.hpp"
#include "scout/core/random.hpp"
#include "scout/episode/episode_start.hpp"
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
    record.status = EpisodeStatus::Success;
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

// A database made by the last build of schema version 1 (tests/experiment/data/
// v1.toml: 12 episodes, the 4 on map 2 stopped by the step cap of 40).
const fs::path kVersion1Database =
    fs::path(SCOUT_SOURCE_DIR) / "tests/experiment/data/results_v1.sqlite";

// Runs SQL on a database file directly, as another program would.
void execSql(const fs::path& db, const std::string& sql) {
  sqlite3* handle = nullptr;
  ASSERT_EQ(sqlite3_open(db.c_str(), &handle), SQLITE_OK);
  char* message = nullptr;
  const int rc = sqlite3_exec(handle, sql.c_str(), nullptr, nullptr, &message);
  const std::string why = message != nullptr ? message : "";
  sqlite3_free(message);
  sqlite3_close(handle);
  ASSERT_EQ(rc, SQLITE_OK) << why;
}

// (name, type, notnull, pk) of every column of the results table.
using ColumnInfo = std::tuple<std::string, std::string, int, int>;
std::vector<ColumnInfo> resultsTableInfo(const fs::path& db) {
  std::vector<ColumnInfo> out;
  sqlite3* handle = nullptr;
  EXPECT_EQ(sqlite3_open_v2(db.c_str(), &handle, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  sqlite3_stmt* s = nullptr;
  EXPECT_EQ(sqlite3_prepare_v2(handle, "PRAGMA table_info(results)", -1, &s, nullptr), SQLITE_OK);
  while (sqlite3_step(s) == SQLITE_ROW) {
    out.emplace_back(reinterpret_cast<const char*>(sqlite3_column_text(s, 1)),
                     reinterpret_cast<const char*>(sqlite3_column_text(s, 2)),
                     sqlite3_column_int(s, 3), sqlite3_column_int(s, 5));
  }
  sqlite3_finalize(s);
  sqlite3_close(handle);
  return out;
}

TEST(StoreTest, ColumnTableKeepsVersion1LayoutAndAddsStatusThenTravel) {
  TempFolder dir;
  const Fixture f;
  {
    ResultStore store(dir / "new.sqlite", ResultStore::Mode::Create);
    f.initialize(store);
  }
  const std::vector<ColumnInfo> old_columns = resultsTableInfo(kVersion1Database);
  const std::vector<ColumnInfo> new_columns = resultsTableInfo(dir / "new.sqlite");
  ASSERT_EQ(old_columns.size(), 30u);
  ASSERT_EQ(new_columns.size(), old_columns.size() + 2);
  for (std::size_t i = 0; i < old_columns.size(); ++i) {
    EXPECT_EQ(new_columns[i], old_columns[i]) << "column " << i;
  }
  EXPECT_EQ(new_columns[30], (ColumnInfo{"status", "TEXT", 0, 0}));     // version 2
  EXPECT_EQ(new_columns.back(), (ColumnInfo{"travel", "REAL", 0, 0}));  // version 3
  // resultColumns() is the table, in its order.
  const std::vector<ResultColumn> declared = resultColumns();
  ASSERT_EQ(declared.size(), new_columns.size());
  for (std::size_t i = 0; i < declared.size(); ++i) {
    EXPECT_EQ(declared[i].name, std::get<0>(new_columns[i]));
  }
  EXPECT_EQ(declared.front().role, ResultColumn::Role::Key);
  EXPECT_EQ(declared.back().role, ResultColumn::Role::Outcome);
}

// One record per EpisodeStatus a stored episode can have.
std::vector<EpisodeRecord> recordOfEveryStatus(const EpisodeRecord& success) {
  std::vector<EpisodeRecord> out(4, success);
  failAtStepCap(out[1], 3);
  failWithoutFrontier(out[2], 9, 10);
  out[3] = EpisodeRecord{};
  out[3].fail(EpisodeStatus::NoStartCell, "the map has no free cell to start from");
  return out;
}

TEST(StoreTest, StatusAndDetailRoundTripThroughTheDatabase) {
  TempFolder dir;
  Fixture f;
  const std::vector<EpisodeRecord> records = recordOfEveryStatus(f.record);
  f.jobs.resize(records.size(), f.jobs[0]);
  for (std::size_t i = 0; i < records.size(); ++i)
    f.jobs[i].key = "s/10x10/0/p/" + std::to_string(i);
  {
    ResultStore store(dir / "r.sqlite", ResultStore::Mode::Create);
    f.initialize(store);
    for (std::size_t i = 0; i < records.size(); ++i) {
      const std::optional<Cell> start = records[i].status == EpisodeStatus::NoStartCell
                                            ? std::nullopt
                                            : std::optional(Cell{1, 2});
      store.insert(f.jobs[i], 10, 10, start, records[i]);
    }
  }
  const auto check = [&](const fs::path& db) {
    const std::vector<ResultRow> rows = ResultStore(db, ResultStore::Mode::ReadOnly).results();
    ASSERT_EQ(rows.size(), records.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
      EXPECT_EQ(rows[i].status, records[i].status) << toString(records[i].status);
      EXPECT_EQ(rows[i].failure, records[i].failure);
      EXPECT_EQ(rows[i].success(), i == 0);
    }
    EXPECT_EQ(rows[3].start, (Cell{-1, -1}));
    EXPECT_FALSE(rows[1].sameOutcome(rows[2]));
  };
  check(dir / "r.sqlite");
  // The same rows as a version 1 database holds them (no status column): the
  // status comes back from success and the failure text.
  fs::copy_file(dir / "r.sqlite", dir / "v1.sqlite");
  execSql(dir / "v1.sqlite",
          "ALTER TABLE results DROP COLUMN travel;"
          "ALTER TABLE results DROP COLUMN status;"
          "UPDATE meta SET value = '1' WHERE key = 'schema_version'");
  ASSERT_EQ(resultsTableInfo(dir / "v1.sqlite").size(), 30u);
  check(dir / "v1.sqlite");
  // A status this build does not know is refused, not guessed.
  execSql(dir / "r.sqlite", "UPDATE results SET status = 'exploded' WHERE job_key LIKE '%/1'");
  EXPECT_THROW((void)ResultStore(dir / "r.sqlite", ResultStore::Mode::ReadOnly).results(), Error);
}

TEST(StoreTest, EpisodeStatusNamesRoundTrip) {
  for (const EpisodeStatus s :
       {EpisodeStatus::NotFinished, EpisodeStatus::Success, EpisodeStatus::StepCap,
        EpisodeStatus::NoReachableFrontier, EpisodeStatus::NoStartCell}) {
    EXPECT_EQ(parseEpisodeStatus(toString(s)), s) << toString(s);
  }
  EXPECT_EQ(toString(EpisodeStatus::StepCap), std::string("step_cap"));  // stored names are fixed
  EXPECT_FALSE(parseEpisodeStatus("Success").has_value());
}

TEST(StoreTest, Version1DatabaseReadsAsItIsAndUpgradesOnWrite) {
  TempFolder dir;
  fs::copy_file(kVersion1Database, dir / "old.sqlite");
  fs::copy_file(kVersion1Database, dir / "shard.sqlite");
  std::vector<ResultRow> before;
  {
    const ResultStore old(dir / "old.sqlite", ResultStore::Mode::ReadOnly);
    EXPECT_NO_THROW(old.requireInitialized());
    EXPECT_EQ(old.meta("schema_version"), "1");
    before = old.results();
  }
  ASSERT_EQ(before.size(), 12u);
  int capped = 0;
  for (const ResultRow& r : before) {
    if (r.map_index == 2) {
      EXPECT_EQ(r.status, EpisodeStatus::StepCap) << r.job_key;
      EXPECT_EQ(r.failure, "step cap of 40 reached");
      ++capped;
    } else {
      EXPECT_EQ(r.status, EpisodeStatus::Success) << r.job_key;
    }
  }
  EXPECT_EQ(capped, 4);
  EXPECT_EQ(resultsTableInfo(dir / "old.sqlite").size(), 30u);  // reading changed nothing
  // Merging an old shard into it: the first write upgrades the database, and
  // the upgraded rows equal the shard's (read the version 1 way).
  {
    ResultStore store(dir / "old.sqlite", ResultStore::Mode::Existing);
    const ResultStore::MergeCounts counts = store.mergeFrom({dir / "shard.sqlite"});
    EXPECT_EQ(counts.added, 0u);
    EXPECT_EQ(counts.identical, 12u);
    EXPECT_EQ(store.meta("schema_version"), std::to_string(kSchemaVersion));
  }
  EXPECT_EQ(resultsTableInfo(dir / "old.sqlite").size(), 32u);
  const std::vector<ResultRow> after =
      ResultStore(dir / "old.sqlite", ResultStore::Mode::ReadOnly).results();
  ASSERT_EQ(after.size(), before.size());
  for (std::size_t i = 0; i < after.size(); ++i) {
    EXPECT_TRUE(after[i].sameOutcome(before[i])) << after[i].job_key;
    EXPECT_EQ(after[i].finished_at, before[i].finished_at);
    // Its jobs moved 4-connected: every step was straight, the travel is the steps.
    EXPECT_EQ(after[i].travel, static_cast<double>(after[i].steps)) << after[i].job_key;
  }
  // An 8-connected job of an old database did not keep its diagonal steps.
  execSql(dir / "shard.sqlite",
          "UPDATE jobs SET params = json_set(params, '$.world.connectivity', 8)");
  for (const ResultRow& r :
       ResultStore(dir / "shard.sqlite", ResultStore::Mode::ReadOnly).results())
    EXPECT_TRUE(std::isnan(r.travel)) << r.job_key;
}

TEST(StoreTest, SameOutcomeLooksAtEveryOutcomeColumn) {
  ResultRow base;
  base.job_key = "k";
  base.status = EpisodeStatus::Success;
  base.covered = {1, 2};
  std::vector<std::function<void(ResultRow&)>> changes = {
      [](ResultRow& r) { r.job_key += "x"; },
      [](ResultRow& r) { r.map_set += "x"; },
      [](ResultRow& r) { r.map_group += "x"; },
      [](ResultRow& r) { ++r.map_index; },
      [](ResultRow& r) { r.planner += "x"; },
      [](ResultRow& r) { ++r.episode; },
      [](ResultRow& r) { ++r.map_seed; },
      [](ResultRow& r) { ++r.episode_seed; },
      [](ResultRow& r) { ++r.width; },
      [](ResultRow& r) { ++r.height; },
      [](ResultRow& r) { ++r.start.x; },
      [](ResultRow& r) { ++r.start.y; },
      [](ResultRow& r) { r.status = EpisodeStatus::StepCap; },
      [](ResultRow& r) { r.failure += "x"; },
      [](ResultRow& r) { ++r.steps; },
      [](ResultRow& r) { r.travel += 0.5; },
      [](ResultRow& r) { ++r.decisions; },
      [](ResultRow& r) { ++r.replans; },
      [](ResultRow& r) { ++r.fallbacks; },
      [](ResultRow& r) { ++r.exhaustive; },
      [](ResultRow& r) { ++r.expansions; },
      [](ResultRow& r) { ++r.reachable; },
      [](ResultRow& r) { ++r.coverable; },
      [](ResultRow& r) { ++r.steps_to[0]; },
      [](ResultRow& r) { ++r.steps_to[1]; },
      [](ResultRow& r) { ++r.steps_to[2]; },
      [](ResultRow& r) { ++r.steps_to[3]; },
      [](ResultRow& r) { r.covered.push_back(3); },
  };
  for (std::size_t i = 0; i < changes.size(); ++i) {
    ResultRow other = base;
    changes[i](other);
    EXPECT_FALSE(base.sameOutcome(other)) << "change " << i;
  }
  ResultRow timed = base;
  timed.wall_time_s = 3;
  timed.decision_time_s = 2;
  timed.finished_at = "now";
  EXPECT_TRUE(base.sameOutcome(timed));
}

}  // namespace
}  // namespace scout::experiment
