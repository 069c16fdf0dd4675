#include "scout/experiment/job_runner.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "experiment_test_support.hpp"
#include "scout/core/error.hpp"
#include "scout/experiment/run_session.hpp"
#include "scout/experiment/runner.hpp"
#include "scout/experiment/slurm.hpp"

namespace scout::experiment {
namespace {

using testing::expectSameDatabase;
using testing::smallConfig;
using testing::TempFolder;

RunOptions options(const std::filesystem::path& db, int jobs = 1) {
  RunOptions o;
  o.db = db;
  o.jobs = jobs;
  o.progress = ProgressStyle::None;
  return o;
}

// The path of a Dask run: jobs run by JobRunners in any order, their outcomes
// sent as bytes, stored by a RunSession: the database of a local run.
TEST(JobRunnerTest, OutcomesAsBytesStoredBySessionAreTheLocalRunsRows) {
  TempFolder dir;
  const ExperimentConfig config = smallConfig(3, 2, 12, 24);
  runExperiment(config, options(dir.path() / "local.db", 2));

  RunSession session(config, options(dir.path() / "remote.db"));
  std::vector<const Job*> todo = session.todo();
  ASSERT_EQ(todo.size(), 12u);
  std::shuffle(todo.begin(), todo.end(), std::mt19937(3));
  JobRunner a(config);
  JobRunner b(config);
  std::vector<JobOutcome> batch;
  for (std::size_t i = 0; i < todo.size(); ++i) {
    batch.push_back((i % 2 == 0 ? a : b).run(*todo[i]));
  }
  const std::string bytes = encodeJobOutcomes(batch);
  const std::vector<JobOutcome> back = decodeJobOutcomes(bytes);
  ASSERT_EQ(back.size(), batch.size());
  for (const JobOutcome& o : back) EXPECT_TRUE(session.store(o));
  // A batch that ran twice (its worker died after it) keeps the first rows.
  EXPECT_FALSE(session.store(back.front()));
  EXPECT_EQ(session.summary().ran, 12u);
  expectSameDatabase(dir.path() / "local.db", dir.path() / "remote.db");

  // Resuming: nothing left to do.
  RunSession again(config, options(dir.path() / "remote.db"));
  EXPECT_TRUE(again.todo().empty());
  EXPECT_EQ(again.summary().already_done, 12u);
  EXPECT_EQ(again.fingerprint(), session.fingerprint());
}

TEST(JobRunnerTest, BadBytesAndUnknownJobsAreErrors) {
  TempFolder dir;
  const ExperimentConfig config = smallConfig(1, 1, 12, 24);
  RunSession session(config, options(dir.path() / "r.db"));
  JobRunner runner(config);
  const std::string bytes = encodeJobOutcomes({runner.run(*session.todo()[0])});
  EXPECT_THROW(decodeJobOutcomes(bytes.substr(0, bytes.size() - 3)), Error);
  EXPECT_THROW(decodeJobOutcomes(bytes + "x"), Error);
  EXPECT_THROW(decodeJobOutcomes("SJO2" + bytes.substr(4)), Error);
  JobOutcome stranger = decodeJobOutcomes(bytes)[0];
  stranger.job_key = "rect/24x24/9/cu/0";
  EXPECT_THROW(session.store(stranger), Error);
}

TEST(SlurmTest, ScriptsRunOneShardPerTaskThenMerge) {
  SlurmArrayParams p;
  p.config = "/data/exp.toml";
  p.db = "/data/results.db";
  p.array = 4;
  p.cpus = 8;
  p.partition = "short";
  const SlurmScripts s = slurmArrayScripts(p, "exp");
  EXPECT_NE(s.array.find("#SBATCH --array=1-4\n"), std::string::npos);
  EXPECT_NE(s.array.find("#SBATCH --cpus-per-task=8\n"), std::string::npos);
  EXPECT_NE(s.array.find("#SBATCH --partition=short\n"), std::string::npos);
  EXPECT_NE(s.array.find("#SBATCH --job-name=scout-exp\n"), std::string::npos);
  EXPECT_NE(s.array.find("--shard \"${I}/4\" --jobs 8"), std::string::npos);
  EXPECT_NE(s.array.find("'/data/results-shards'/\"shard-${I}-of-4.db\""), std::string::npos);
  EXPECT_NE(s.merge.find("experiment merge '/data/results.db'"), std::string::npos);
  EXPECT_NE(s.submit.find("--dependency=afterok:"), std::string::npos);
  EXPECT_EQ(shellQuote("it's"), "'it'\\''s'");
  p.array = 0;
  EXPECT_THROW(slurmArrayScripts(p, "exp"), ParameterError);
  p.array = 2;
  p.time = "1 hour";
  EXPECT_THROW(slurmArrayScripts(p, "exp"), ParameterError);
}

}  // namespace
}  // namespace scout::experiment
