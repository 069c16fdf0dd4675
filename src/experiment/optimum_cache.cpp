#include "scout/experiment/optimum_cache.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <set>
#include <tuple>

#include "scout/core/error.hpp"
#include "scout/core/worker_pool.hpp"
#include "scout/world/sensor_json.hpp"

namespace scout::experiment {

namespace {

using Json = nlohmann::ordered_json;

std::string hex64(std::uint64_t v) {
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(v));
  return buffer;
}

// Bumped whenever the bounds' algorithms change what they compute, so that a
// cache made by an older build is not taken for this one's.
constexpr int kOptimumAlgorithm = 1;

}  // namespace

std::string mapFingerprint(const OccupancyGrid& truth) {
  std::uint64_t hash =
      fnv1a64(std::to_string(truth.width()) + "x" + std::to_string(truth.height()) + ":");
  const std::size_t n =
      static_cast<std::size_t>(truth.width()) * static_cast<std::size_t>(truth.height());
  const std::string_view cells(reinterpret_cast<const char*>(truth.data()), n * sizeof(CellState));
  return hex64(fnv1a64(cells, hash));
}

optimum::OptimumParams optimumParams(const ExperimentConfig& config) {
  config.optimum.validate();
  optimum::OptimumParams p;
  p.sensor = config.world.sensor;
  p.connectivity = config.world.connectivity;
  p.done_unexplored = config.world.done_unexplored;
  // The budget: half for the UB's local search, half for the LB's LP.
  p.upper.time_limit_s = config.optimum.time_limit_s / 2;
  p.upper.perturbations = config.optimum.perturbations;
  p.lower.lp_params.time_limit_s = config.optimum.time_limit_s / 2;
  return p;
}

std::string optimumParamsJson(const ExperimentConfig& config) {
  const optimum::OptimumParams p = optimumParams(config);
  Json j;
  j["algorithm"] = kOptimumAlgorithm;
  j["sensor"] = sensorJson(p.sensor);
  j["connectivity"] = p.connectivity == Connectivity::Eight ? 8 : 4;
  j["done_unexplored"] = p.done_unexplored;
  j["time_limit_s"] = config.optimum.time_limit_s;
  j["upper"] = {{"exponents", p.upper.exponents},
                {"max_rounds", p.upper.max_rounds},
                {"perturbations", p.upper.perturbations},
                {"seed", std::to_string(p.upper.seed)}};
  j["lower"] = {{"lp", p.lower.lp},
                {"max_nonzeros", p.lower.lp_params.max_nonzeros},
                {"max_witnesses", p.lower.max_witnesses}};
  return j.dump();
}

std::string optimumParamsHash(const ExperimentConfig& config) {
  return hex64(fnv1a64(optimumParamsJson(config)));
}

OptimumRow optimumRow(const optimum::OptimumResult& result, const std::string& map_fingerprint,
                      Cell start, const ExperimentConfig& config) {
  const optimum::OptimumParams p = optimumParams(config);
  OptimumRow row;
  row.map_fingerprint = map_fingerprint;
  row.start = start;
  row.params_hash = optimumParamsHash(config);
  row.params = optimumParamsJson(config);
  row.feasible = result.feasible && result.upper.status == optimum::BoundStatus::Found;
  row.coverable = static_cast<std::int64_t>(result.coverable);
  row.lb = result.lower.steps;
  row.ub = result.upper.steps;
  row.lp_status = optimum::toString(result.lower.lp.status);
  row.greedy = result.upper.greedy_steps;
  // The UB's local search stops at its deadline; one that ran into it was cut.
  row.limited = result.lower.lp.status == optimum::LpStatus::TimeLimit ||
                result.upper.time_s >= p.upper.time_limit_s;
  row.lb_seconds = result.lower.time_s;
  row.ub_seconds = result.upper.time_s;
  row.seconds = result.time_s;
  return row;
}

OptimumSummary computeOptima(const ExperimentConfig& config, const std::vector<Job>& jobs,
                             ResultStore& store, int threads, int shard_index, int shard_count,
                             std::ostream* log) {
  OptimumSummary summary;
  if (!config.optimum.enabled) return summary;
  const auto t0 = std::chrono::steady_clock::now();
  const std::string hash = optimumParamsHash(config);
  const optimum::OptimumParams params = optimumParams(config);
  store.setMeta(
      "optimum",
      Json{{"params_hash", hash}, {"params", Json::parse(optimumParamsJson(config))}}.dump());

  struct Task {
    std::string label;  // SET/GROUP/MAP/x,y
    std::shared_ptr<const OccupancyGrid> truth;
    std::string fingerprint;
    Cell start;
  };
  std::vector<Task> todo;
  std::map<std::tuple<std::size_t, std::string, int>, std::shared_ptr<const OccupancyGrid>> maps;
  std::map<std::tuple<std::size_t, std::string, int>, std::optional<Cell>> marked;
  std::map<std::tuple<std::size_t, std::string, int>, std::string> fingerprints;
  std::set<std::tuple<std::size_t, std::string, int, int, int>> seen;
  for (const Job& job : jobs) {
    const auto key = std::make_tuple(job.set_index, job.map_group, job.map_index);
    auto it = maps.find(key);
    if (it == maps.end()) {
      JobMap built = buildJobMap(config, job);
      it = maps.emplace(key, std::make_shared<const OccupancyGrid>(std::move(built.truth))).first;
      marked[key] = built.marked_start;
      fingerprints[key] = mapFingerprint(*it->second);
      store.recordMapFingerprint(job.map_set, job.map_group, job.map_index, fingerprints[key]);
    }
    const std::optional<Cell> start = jobStart(config, job, *it->second, marked[key]);
    if (!start) continue;
    if (!seen.emplace(job.set_index, job.map_group, job.map_index, start->x, start->y).second) {
      continue;
    }
    const std::string label = job.map_set + "/" + job.map_group + "/" +
                              std::to_string(job.map_index) + "/" + std::to_string(start->x) + "," +
                              std::to_string(start->y);
    if (!inShard(label, shard_index, shard_count)) continue;
    ++summary.starts;
    if (store.optimum(fingerprints[key], *start, hash)) {
      ++summary.cached;
      continue;
    }
    todo.push_back({label, it->second, fingerprints[key], *start});
  }
  // Two map sets can hold the same map: compute each (content, start) once.
  {
    std::set<std::tuple<std::string, int, int>> unique;
    std::vector<Task> kept;
    for (Task& t : todo) {
      if (unique.emplace(t.fingerprint, t.start.x, t.start.y).second) {
        kept.push_back(std::move(t));
      } else {
        ++summary.cached;
      }
    }
    todo = std::move(kept);
  }
  maps.clear();
  if (log != nullptr) {
    *log << "scout experiment: optimum of " << summary.starts << " map start(s), " << summary.cached
         << " cached, " << todo.size() << " to compute (time limit "
         << formatNumber(config.optimum.time_limit_s) << " s each)\n"
         << std::flush;
  }
  std::mutex mutex;
  const std::size_t workers =
      std::max<std::size_t>(1, std::min<std::size_t>(static_cast<std::size_t>(threads),
                                                     std::max<std::size_t>(todo.size(), 1)));
  parallelFor(todo.size(), workers, [&](std::size_t, std::size_t i) {
    const Task& task = todo[i];
    const optimum::OptimumResult result = optimum::solveOptimum(*task.truth, task.start, params);
    const OptimumRow row = optimumRow(result, task.fingerprint, task.start, config);
    const std::lock_guard lock(mutex);
    store.insertOptimum(row);
    ++summary.computed;
    summary.limited += row.limited ? 1 : 0;
    if (log != nullptr) {
      char line[256];
      std::snprintf(line, sizeof line,
                    "scout experiment: optimum %zu/%zu %s: LB %lld, UB %lld (gap %.1f %%)%s in "
                    "%.1f s\n",
                    summary.computed, todo.size(), task.label.c_str(),
                    static_cast<long long>(row.lb), static_cast<long long>(row.ub),
                    100 * result.gap(), row.limited ? ", a time limit bound" : "", row.seconds);
      *log << line << std::flush;
    }
  });
  summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return summary;
}

}  // namespace scout::experiment
