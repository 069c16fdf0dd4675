#include "scout/experiment/runner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <map>
#include <mutex>
#include <ostream>
#include <set>
#include <sstream>

#include "progress.hpp"
#include "scout/core/error.hpp"
#include "scout/core/random.hpp"
#include "scout/core/seed_rules.hpp"
#include "scout/core/worker_pool.hpp"
#include "scout/experiment/job_runner.hpp"
#include "scout/experiment/run_session.hpp"
#include "scout/grid/random_rectangles.hpp"
#include "scout/grid/start_cell.hpp"
#include "scout/planner/planner_registry.hpp"
#include "scout/rollout/planner_factory.hpp"

namespace scout::experiment {

void RunOptions::validate() const {
  if (db.empty()) throw ParameterError("--db", "\"\"", "a results database file");
  requireInRange("--jobs", jobs, 1, 256);
  requireInRange("shard count K", shard_count, 1, 1 << 20);
  requireInRange("shard index I", shard_index, 1, shard_count);
}

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

std::map<std::string, std::string> plannerBehaviour(const ExperimentConfig& config,
                                                    const ModelFiles& models) {
  RandomRectanglesParams probe;
  probe.width = probe.height = 24;
  probe.density_min = probe.density_max = 0.25;
  probe.max_obstacle_size = 4;
  const OccupancyGrid map = generateRandomRectangles(probe, 1);
  const std::optional<Cell> start = drawStartCell(map, startCellSeed(1));
  EpisodeParams params;
  params.sensor = config.world.sensor;
  params.connectivity = config.world.connectivity;
  params.mode = config.world.mode;
  params.done_unexplored = config.world.done_unexplored;
  params.seed = 1;
  std::map<std::string, std::string> out;
  for (const PlannerSpec& p : config.planners) {
    const std::unique_ptr<FutureReturnModel> model = models.load(p);
    const auto planner =
        makePlanner(p.config, config.world.sensor,
                    PlannerResources{model.get(), &map, config.world.done_unexplored});
    const EpisodeRecord r = runEpisode(map, *start, *planner, params);
    std::uint64_t hash = fnv1a64(std::to_string(r.steps) + "/" + std::to_string(r.decisions));
    for (const Cell c : r.trajectory) {
      hash = fnv1a64(std::to_string(c.x) + "," + std::to_string(c.y) + ";", hash);
    }
    const std::uint64_t settings = fnv1a64(plannerParamsJson(p) + worldParamsJson(config.world));
    char text[40];
    std::snprintf(text, sizeof text, "%016llx:%016llx", static_cast<unsigned long long>(settings),
                  static_cast<unsigned long long>(hash));
    out[p.label] = text;
  }
  return out;
}

RunSummary runExperiment(const ExperimentConfig& config, const RunOptions& options) {
  RunSession session(config, options);
  RunSummary& summary = session.summary();
  const std::vector<const Job*>& todo = session.todo();
  std::ostream* log = options.log;
  if (log != nullptr) {
    *log << "scout experiment: " << summary.jobs_total << " jobs, " << summary.already_done
         << " already done, " << summary.in_shard << " to run";
    if (options.shard_count > 1) {
      *log << " in shard " << options.shard_index << "/" << options.shard_count;
    }
    *log << " on "
         << std::min<std::size_t>(static_cast<std::size_t>(options.jobs),
                                  std::max<std::size_t>(summary.in_shard, 1))
         << " thread(s) into " << options.db.string() << '\n';
  }
  if (options.dry_run || todo.empty()) return summary;

  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex mutex;
  std::condition_variable ready;
  std::deque<JobOutcome> queue;
  std::exception_ptr error;
  const int workers =
      static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(options.jobs), todo.size()));
  int active = workers;
  // Each worker gets its own runner (its own instance of every model), all
  // made before the first job runs.
  std::vector<std::unique_ptr<JobRunner>> runners;
  for (int w = 0; w < workers; ++w) {
    runners.push_back(std::make_unique<JobRunner>(config, options.models));
  }

  const auto work = [&](std::size_t worker) {
    try {
      while (!stop.load()) {
        const std::size_t i = next.fetch_add(1);
        if (i >= todo.size()) break;
        JobOutcome done = runners[worker]->run(*todo[i]);
        {
          const std::lock_guard lock(mutex);
          queue.push_back(std::move(done));
        }
        ready.notify_one();
      }
    } catch (...) {
      const std::lock_guard lock(mutex);
      if (!error) error = std::current_exception();
      stop = true;
    }
    {
      const std::lock_guard lock(mutex);
      --active;
    }
    ready.notify_one();
  };

  const bool bar = options.progress == ProgressStyle::Bar ||
                   (options.progress == ProgressStyle::Auto && options.log_is_terminal);
  Progress progress(options.progress == ProgressStyle::None ? nullptr : log, bar, todo.size(),
                    "scout experiment");
  const auto t0 = Clock::now();
  // Thread w of the pool is worker w - 1 (its own models).
  BackgroundWorkers pool(static_cast<std::size_t>(workers), [&](std::size_t w) { work(w - 1); });
  // Declared after the pool, so destroyed first: on every way out, errors
  // included, the workers stop after their current episode, then are joined.
  struct StopOnExit {
    std::atomic<bool>& stop;
    ~StopOnExit() { stop = true; }
  } stop_on_exit{stop};
  const int started = static_cast<int>(pool.started());
  {
    const std::lock_guard lock(mutex);
    active -= workers - started;
  }
  if (started < workers && log != nullptr) {
    *log << "scout experiment: " << started << " of " << workers
         << " threads started; the jobs run on " << std::max(started, 1) << '\n';
  }
  if (started == 0) {
    // No thread could start: the jobs run here, then are stored below.
    {
      const std::lock_guard lock(mutex);
      active = 1;
    }
    work(0);
  }

  std::deque<JobOutcome> batch;
  while (true) {
    {
      std::unique_lock lock(mutex);
      ready.wait_for(lock, std::chrono::milliseconds(250),
                     [&] { return !queue.empty() || active == 0; });
      batch.swap(queue);
      if (batch.empty() && active == 0) break;
    }
    for (const JobOutcome& f : batch) session.store(f);
    batch.clear();
    progress.update(summary.ran, summary.failed);
    if (options.poll) options.poll();
  }
  summary.wall_s = since(t0);
  {
    const std::lock_guard lock(mutex);
    if (error) std::rethrow_exception(error);
  }
  progress.finish();
  if (log != nullptr) {
    char line[256];
    std::snprintf(line, sizeof line,
                  "scout experiment: ran %zu episodes in %.2f s (%.1f episodes/s on %d "
                  "thread(s)), %zu failed; writing results took %.3f s (%.2f %% of the run)\n",
                  summary.ran, summary.wall_s, summary.episodesPerSecond(), workers, summary.failed,
                  summary.write_s,
                  summary.wall_s > 0 ? 100 * summary.write_s / summary.wall_s : 0.0);
    *log << line << std::flush;
  }
  return summary;
}

}  // namespace scout::experiment
