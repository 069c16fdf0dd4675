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
#include <nlohmann/json.hpp>
#include <ostream>
#include <set>
#include <sstream>

#include "progress.hpp"
#include "scout/core/error.hpp"
#include "scout/core/random.hpp"
#include "scout/core/seed_rules.hpp"
#include "scout/core/worker_pool.hpp"
#include "scout/experiment/optimum_cache.hpp"
#include "scout/experiment/store.hpp"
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

StoreMeta metaOf(const ExperimentConfig& config, const ModelFiles& models) {
  StoreMeta meta;
  meta.behaviour = plannerBehaviour(config, models);
  meta.config_name = config.name;
  meta.config_text = config.source_text;
  for (const PlannerSpec& p : config.planners) {
    meta.planners.push_back(p.label);
    if (!p.baseline.empty()) meta.baselines[p.label] = p.baseline;
  }
  for (const MapSetSpec& s : config.map_sets) meta.map_sets.push_back(s.name);
  return meta;
}

// The config's meta first, then whatever only the database knew.
StoreMeta unionMeta(const StoreMeta& stored, const StoreMeta& fresh) {
  StoreMeta out = fresh;
  for (const std::string& p : stored.planners) {
    if (std::find(out.planners.begin(), out.planners.end(), p) == out.planners.end()) {
      out.planners.push_back(p);
    }
  }
  for (const std::string& s : stored.map_sets) {
    if (std::find(out.map_sets.begin(), out.map_sets.end(), s) == out.map_sets.end()) {
      out.map_sets.push_back(s);
    }
  }
  for (const auto& [label, baseline] : stored.baselines) out.baselines.emplace(label, baseline);
  for (const auto& [label, hash] : stored.behaviour) out.behaviour.emplace(label, hash);
  return out;
}

// The first top-level key path where two JSON documents differ, for messages.
std::string firstDifference(const nlohmann::json& a, const nlohmann::json& b,
                            const std::string& path) {
  if (a.is_object() && b.is_object()) {
    std::set<std::string> keys;
    for (const auto& [k, v] : a.items()) keys.insert(k);
    for (const auto& [k, v] : b.items()) keys.insert(k);
    for (const std::string& k : keys) {
      const std::string sub = path.empty() ? k : path + "." + k;
      if (!a.contains(k)) return sub + " (new)";
      if (!b.contains(k)) return sub + " (gone)";
      if (a[k] != b[k]) return firstDifference(a[k], b[k], sub);
    }
    return path;
  }
  return path + ": " + a.dump() + " -> " + b.dump();
}

// Behaviour entries are "PARAMS:PROBE" (two hashes): a probe that changed
// while the planner's parameters did not means another build.
void checkBehaviour(const StoreMeta& stored, const StoreMeta& fresh, const RunOptions& options) {
  if (options.allow_other_build) return;
  for (const auto& [label, value] : fresh.behaviour) {
    const auto it = stored.behaviour.find(label);
    if (it == stored.behaviour.end() || it->second == value) continue;
    const std::string& old = it->second;
    if (old.substr(0, old.find(':')) != value.substr(0, value.find(':'))) continue;
    throw Error(options.db.string() + " was made by a build whose planner " + label +
                " behaves differently from this one (probe episode " + old + " then, " + value +
                " now): its results would not match what this build computes. Use a new "
                "database, or --allow-other-build to mix them anyway.");
  }
}

// Checks the config's jobs against the database's job list; returns the jobs
// to add to the list.
std::vector<Job> reconcile(const ResultStore& store, const std::vector<Job>& jobs,
                           const RunOptions& options) {
  const std::map<std::string, std::string> stored = store.jobs();
  std::vector<Job> added;
  std::size_t changed = 0;
  std::string example;
  std::set<std::string> in_config;
  for (const Job& job : jobs) {
    in_config.insert(job.key);
    const auto it = stored.find(job.key);
    if (it == stored.end()) {
      added.push_back(job);
    } else if (it->second != job.params) {
      if (changed++ == 0) {
        example = "job " + job.key + ": " +
                  firstDifference(nlohmann::json::parse(it->second),
                                  nlohmann::json::parse(job.params), "");
      }
    }
  }
  const std::size_t removed = std::count_if(
      stored.begin(), stored.end(), [&](const auto& kv) { return in_config.count(kv.first) == 0; });
  const std::string db = options.db.string();
  if (changed > 0) {
    throw Error(
        db + " was made by a config whose jobs differ from this one: " + std::to_string(changed) +
        " job(s) have other parameters under the same name, " + "e.g. " + example +
        ". Results made with other parameters cannot be mixed; use a new database "
        "(or give the changed planner / map set a new name and run with --extend).");
  }
  if ((!added.empty() || removed > 0) && !options.extend) {
    throw Error(db + " was made by a config with another job list: this config adds " +
                std::to_string(added.size()) + " job(s) and lacks " + std::to_string(removed) +
                " of the database's " + std::to_string(stored.size()) +
                ". Run with --extend to add the new jobs (the database keeps all its jobs and "
                "results), or use a new database.");
  }
  return added;
}

struct Finished {
  std::size_t todo_index;
  int width;
  int height;
  std::optional<Cell> start;
  EpisodeRecord record;
};

// The last map a worker built: consecutive jobs mostly share one.
struct MapCache {
  std::size_t set = SIZE_MAX;
  std::string group;
  int index = -1;
  OccupancyGrid grid;
  std::optional<Cell> marked_start;  // the start the map file marks
};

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
  options.validate();
  const std::vector<Job> jobs = expandJobs(config);
  RunSummary summary;
  summary.jobs_total = jobs.size();
  std::ostream* log = options.log;
  const ModelFiles& files = options.models != nullptr ? *options.models : noModelFiles();

  // A dry run on a database that does not exist yet creates nothing.
  std::optional<ResultStore> store;
  if (!options.dry_run || std::filesystem::exists(options.db)) {
    store.emplace(options.db, ResultStore::Mode::Create);
  }
  const StoreMeta meta = metaOf(config, files);
  if (!store || !store->initialized()) {
    summary.jobs_added = jobs.size();
    if (!options.dry_run) store->initialize(jobs, meta);
  } else {
    store->requireInitialized();
    const StoreMeta stored = store->storeMeta();
    checkBehaviour(stored, meta, options);
    const std::vector<Job> added = reconcile(*store, jobs, options);
    summary.jobs_added = added.size();
    if (!added.empty() && !options.dry_run) {
      store->addJobs(added, unionMeta(stored, meta));
    }
  }

  if (config.optimum.enabled && !options.dry_run) {
    const OptimumSummary optima = computeOptima(config, jobs, *store, options.jobs,
                                                options.shard_index, options.shard_count, log);
    summary.optima_computed = optima.computed;
    summary.optima_cached = optima.cached;
    summary.optimum_s = optima.wall_s;
  }

  const std::unordered_set<std::string> finished =
      store && store->initialized() ? store->finishedKeys() : std::unordered_set<std::string>{};
  std::vector<const Job*> todo;
  for (const Job& job : jobs) {
    if (finished.count(job.key) != 0) {
      ++summary.already_done;
    } else if (inShard(job.key, options.shard_index, options.shard_count)) {
      todo.push_back(&job);
    }
  }
  summary.in_shard = todo.size();
  if (log != nullptr) {
    *log << "scout experiment: " << jobs.size() << " jobs, " << summary.already_done
         << " already done, " << todo.size() << " to run";
    if (options.shard_count > 1) {
      *log << " in shard " << options.shard_index << "/" << options.shard_count;
    }
    *log << " on "
         << std::min<std::size_t>(static_cast<std::size_t>(options.jobs),
                                  std::max<std::size_t>(todo.size(), 1))
         << " thread(s) into " << options.db.string() << '\n';
  }
  if (options.dry_run || todo.empty()) return summary;

  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex mutex;
  std::condition_variable ready;
  std::deque<Finished> queue;
  std::exception_ptr error;
  const int workers =
      static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(options.jobs), todo.size()));
  int active = workers;
  // Each worker gets its own instance of every model (predict() writes into
  // the instance's buffer), all loaded before the first job runs.
  std::vector<std::vector<std::unique_ptr<FutureReturnModel>>> models(
      static_cast<std::size_t>(workers));
  for (auto& own : models) {
    for (const PlannerSpec& p : config.planners) own.push_back(files.load(p));
  }

  const auto work = [&](std::size_t worker) {
    MapCache cache;
    try {
      while (!stop.load()) {
        const std::size_t i = next.fetch_add(1);
        if (i >= todo.size()) break;
        const Job& job = *todo[i];
        if (cache.set != job.set_index || cache.group != job.map_group ||
            cache.index != job.map_index) {
          JobMap built = buildJobMap(config, job);
          cache.grid = std::move(built.truth);
          cache.marked_start = built.marked_start;
          cache.set = job.set_index;
          cache.group = job.map_group;
          cache.index = job.map_index;
        }
        Finished done{i, cache.grid.width(), cache.grid.height(), std::nullopt, {}};
        done.start = jobStart(config, job, cache.grid, cache.marked_start);
        if (done.start) {
          // The runner hands every planner the true map; only "bound" uses it.
          const auto planner =
              makePlanner(config.planners[job.planner_index].config, config.world.sensor,
                          PlannerResources{models[worker][job.planner_index].get(), &cache.grid,
                                           config.world.done_unexplored});
          done.record =
              runEpisode(cache.grid, *done.start, *planner, jobEpisodeParams(config, job));
        } else {
          done.record.fail(EpisodeStatus::NoStartCell, "the map has no free cell to start from");
        }
        done.record.trajectory = {};  // not stored; only the start is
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

  std::deque<Finished> batch;
  while (true) {
    {
      std::unique_lock lock(mutex);
      ready.wait_for(lock, std::chrono::milliseconds(250),
                     [&] { return !queue.empty() || active == 0; });
      batch.swap(queue);
      if (batch.empty() && active == 0) break;
    }
    for (Finished& f : batch) {
      const auto tw = Clock::now();
      store->insert(*todo[f.todo_index], f.width, f.height, f.start, f.record);
      summary.write_s += since(tw);
      ++summary.ran;
      summary.failed += f.record.success() ? 0 : 1;
      summary.episode_s += f.record.wall_time_s;
    }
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
