// Kills `scout experiment run` with SIGKILL at random moments, resumes it, and
// checks that the database ends up as an uninterrupted run's: same rows, no
// duplicates, never a corrupt file.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sqlite3.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <thread>

#include "experiment_test_support.hpp"
#include "scout/core/random.hpp"

extern char** environ;

namespace scout::experiment {
namespace {

using testing::TempFolder;
namespace fs = std::filesystem;

#ifdef SCOUT_EXECUTABLE

pid_t spawnScout(const std::vector<std::string>& args) {
  std::vector<std::string> all{SCOUT_EXECUTABLE};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  EXPECT_EQ(rc, 0) << "cannot start " << SCOUT_EXECUTABLE;
  return pid;
}

int waitFor(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return status;
}

// One integer from a query on the database.
std::int64_t queryInteger(const fs::path& db, const std::string& sql) {
  sqlite3* handle = nullptr;
  EXPECT_EQ(sqlite3_open_v2(db.c_str(), &handle, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  sqlite3_stmt* stmt = nullptr;
  EXPECT_EQ(sqlite3_prepare_v2(handle, sql.c_str(), -1, &stmt, nullptr), SQLITE_OK)
      << sqlite3_errmsg(handle);
  std::int64_t value = -1;
  if (sqlite3_step(stmt) == SQLITE_ROW) value = sqlite3_column_int64(stmt, 0);
  sqlite3_finalize(stmt);
  sqlite3_close(handle);
  return value;
}

// Rows in the results table, -1 before the table exists.
std::int64_t rowCount(const fs::path& db) {
  if (!fs::exists(db)) return -1;
  sqlite3* handle = nullptr;
  if (sqlite3_open_v2(db.c_str(), &handle, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    sqlite3_close(handle);
    return -1;
  }
  sqlite3_busy_timeout(handle, 1000);
  sqlite3_stmt* stmt = nullptr;
  std::int64_t value = -1;
  if (sqlite3_prepare_v2(handle, "SELECT count(*) FROM results", -1, &stmt, nullptr) == SQLITE_OK &&
      sqlite3_step(stmt) == SQLITE_ROW) {
    value = sqlite3_column_int64(stmt, 0);
  }
  sqlite3_finalize(stmt);
  sqlite3_close(handle);
  return value;
}

// PRAGMA integrity_check's first line, or the error. Read-write, as the
// resumed run opens it: a kill inside the first transaction (before the file
// is in WAL mode) leaves a hot rollback journal, which the next read-write
// opener rolls back (SQLite's recovery) and a read-only one cannot ("attempt
// to write a readonly database", 1 kill in about 25 at the file's creation).
std::string integrity(const fs::path& db) {
  sqlite3* handle = nullptr;
  sqlite3_open_v2(db.c_str(), &handle, SQLITE_OPEN_READWRITE, nullptr);
  sqlite3_stmt* stmt = nullptr;
  sqlite3_prepare_v2(handle, "PRAGMA integrity_check", -1, &stmt, nullptr);
  std::string out;
  const int rc = sqlite3_step(stmt);
  if (rc == SQLITE_ROW) {
    out = reinterpret_cast<const char*>(sqlite3_column_text(stmt, 0));
  } else {
    out = "error " + std::to_string(rc) + ": " + sqlite3_errmsg(handle);
  }
  sqlite3_finalize(stmt);
  sqlite3_close(handle);
  return out;
}

TEST(KillTest, SigkillAtRandomMomentsThenResumeEqualsAnUninterruptedRun) {
  TempFolder dir;
  // 20 maps x 3 planners x 5 episodes of 50 x 50: about a second of work.
  const std::string config =
      "episodes = 5\n[[map_sets]]\nname = \"rect\"\ngenerator = \"rectangles\"\nsize = 50\n"
      "count = 20\nbase_seed = 11\n"
      "[[planners]]\nname = \"a\"\nplanner = \"cost-utility\"\nbeta = 15\n"
      "[[planners]]\nname = \"b\"\nplanner = \"cost-utility\"\nbeta = 5\n"
      "[[planners]]\nname = \"c\"\nplanner = \"paper\"\n";
  testing::writeFile(dir / "kill.toml", config);
  const std::string cfg = (dir / "kill.toml").string();
  const fs::path reference = dir / "reference.sqlite";
  const fs::path killed = dir / "killed.sqlite";
  ASSERT_EQ(waitFor(spawnScout(
                {"experiment", "run", cfg, "--db", reference.string(), "--jobs", "2", "-q"})),
            0);
  const std::int64_t total = queryInteger(reference, "SELECT count(*) FROM results");
  ASSERT_EQ(total, 300);

  // Kill moments, each defined by what the run has done, never by a delay (so
  // the test means the same on a fast and on a slow machine): at once (start-up),
  // as soon as the database file appears (schema and job list being written),
  // and then, five times, as soon as the results table holds a few more rows
  // than the last kill left (a random 5 .. 40 more; at most total - 20, so
  // the run is always still going).
  Rng rng(20240501);
  int interrupted = 0;
  int partial = 0;
  std::int64_t rows_before = 0;
  for (int attempt = 0; attempt < 7; ++attempt) {
    const std::int64_t target =
        attempt < 2 ? -1 : std::min<std::int64_t>(total - 20, rows_before + rng.uniformInt(5, 40));
    const pid_t pid =
        spawnScout({"experiment", "run", cfg, "--db", killed.string(), "--jobs", "2", "-q"});
    // A generous bound on a stuck run only; the kill moment is the condition.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
    while (attempt > 0 && std::chrono::steady_clock::now() < deadline &&
           waitpid(pid, nullptr, WNOHANG) == 0) {
      if (attempt == 1 && fs::exists(killed)) break;
      if (attempt >= 2 && rowCount(killed) >= target) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    kill(pid, SIGKILL);
    const int status = waitFor(pid);
    interrupted += WIFSIGNALED(status) ? 1 : 0;
    if (!fs::exists(killed)) continue;
    EXPECT_EQ(integrity(killed), "ok") << "after kill " << attempt;
    const std::int64_t rows = rowCount(killed);
    if (rows < 0) continue;  // killed before the schema was committed
    EXPECT_EQ(rows, queryInteger(killed, "SELECT count(DISTINCT job_key) FROM results"));
    EXPECT_GE(rows, rows_before) << "a kill lost committed rows";
    // Every stored row is complete: its curve has at least a byte per step.
    EXPECT_EQ(queryInteger(killed,
                           "SELECT count(*) FROM results WHERE length(coverage_curve) < steps + 1"),
              0);
    partial += rows > 0 && rows < total;
    rows_before = rows;
  }
  RecordProperty("kills_that_left_a_partial_run", partial);
  EXPECT_GE(partial, 3) << "too few kills landed mid-run";
  EXPECT_GE(interrupted, 5) << "the runs finished before they could be killed";
  ASSERT_EQ(
      waitFor(spawnScout({"experiment", "run", cfg, "--db", killed.string(), "--jobs", "1", "-q"})),
      0);
  testing::expectSameDatabase(reference, killed);
  EXPECT_EQ(queryInteger(killed, "SELECT count(*) FROM results"), total);
  EXPECT_EQ(integrity(killed), "ok");
}

#else

TEST(KillTest, NeedsTheScoutExecutable) { GTEST_SKIP() << "built without the scout tool"; }

#endif

}  // namespace
}  // namespace scout::experiment
