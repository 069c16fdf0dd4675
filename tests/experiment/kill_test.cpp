// Kills `scout experiment run` with SIGKILL at random moments, resumes it, and
// checks that the database ends up as an uninterrupted run's: same rows, no
// duplicates, never a corrupt file.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sqlite3.h>
#include <sys/wait.h>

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

std::string integrity(const fs::path& db) {
  sqlite3* handle = nullptr;
  sqlite3_open_v2(db.c_str(), &handle, SQLITE_OPEN_READONLY, nullptr);
  sqlite3_stmt* stmt = nullptr;
  sqlite3_prepare_v2(handle, "PRAGMA integrity_check", -1, &stmt, nullptr);
  std::string out;
  if (sqlite3_step(stmt) == SQLITE_ROW) {
    out = reinterpret_cast<const char*>(sqlite3_column_text(stmt, 0));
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

  // Kill moments: some during start-up and schema creation, most mid-run.
  Rng rng(20240501);
  int interrupted = 0;
  for (int attempt = 0; attempt < 6; ++attempt) {
    const int delay_ms = attempt == 0 ? 2 : static_cast<int>(rng.uniformInt(5, 250));
    const pid_t pid =
        spawnScout({"experiment", "run", cfg, "--db", killed.string(), "--jobs", "2", "-q"});
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    kill(pid, SIGKILL);
    const int status = waitFor(pid);
    interrupted += WIFSIGNALED(status) ? 1 : 0;
    if (!fs::exists(killed)) continue;
    EXPECT_EQ(integrity(killed), "ok") << "after a kill at " << delay_ms << " ms";
    const std::int64_t tables =
        queryInteger(killed, "SELECT count(*) FROM sqlite_master WHERE name = 'results'");
    if (tables == 1) {
      EXPECT_EQ(queryInteger(killed, "SELECT count(*) FROM results"),
                queryInteger(killed, "SELECT count(DISTINCT job_key) FROM results"));
    }
  }
  EXPECT_GE(interrupted, 3) << "the runs finished before they could be killed";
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
