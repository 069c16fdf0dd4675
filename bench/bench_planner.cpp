// Whole decisions and whole episodes of the frontier planner on the paper's
// random maps (generator defaults) at L = 50, 150 and 500.
#include <benchmark/benchmark.h>

#include <memory>

#include "scout/episode/episode.hpp"
#include "scout/grid/random_rectangles.hpp"
#include "scout/grid/start_cell.hpp"
#include "scout/planner/planner_registry.hpp"
#include "scout/rollout/planner_factory.hpp"

namespace {

using namespace scout;

OccupancyGrid benchMap(int size, std::uint64_t seed) {
  RandomRectanglesParams p;
  p.width = p.height = size;
  return generateRandomRectangles(p, seed);
}

// Time per decision inside real episodes (the planner keeps its incremental
// frontier and passability between decisions, as it does in use): each
// iteration runs one episode and reports its mean decision time.
void BM_Decision(benchmark::State& state, const std::string& planner_name, bool reference) {
  const int size = static_cast<int>(state.range(0));
  const int n = static_cast<int>(state.range(1));
  const OccupancyGrid truth = benchMap(size, 1);
  const Cell start = *drawStartCell(truth, 1);
  PlannerConfig config = defaultPlannerConfig(planner_name);
  config.frontier.sampling = {n, std::min(n, 12)};
  config.frontier.reference = reference;
  auto planner = makePlanner(config, SensorModel{});
  std::uint64_t seed = 0;
  std::int64_t decisions = 0;
  std::int64_t expansions = 0;
  for (auto _ : state) {
    EpisodeParams ep;
    ep.seed = ++seed;
    const EpisodeRecord r = runEpisode(truth, start, *planner, ep);
    decisions += r.decisions;
    expansions += r.expansions;
    state.SetIterationTime(r.decision_time_s /
                           static_cast<double>(std::max<std::int64_t>(1, r.decisions)));
  }
  state.counters["decisions/episode"] =
      static_cast<double>(decisions) / static_cast<double>(state.iterations());
  state.counters["expansions/decision"] =
      static_cast<double>(expansions) / static_cast<double>(std::max<std::int64_t>(1, decisions));
}

void BM_Episode(benchmark::State& state, const std::string& planner_name) {
  const int size = static_cast<int>(state.range(0));
  const OccupancyGrid truth = benchMap(size, 2);
  const Cell start = *drawStartCell(truth, 2);
  auto planner = makePlanner(defaultPlannerConfig(planner_name), SensorModel{});
  std::uint64_t seed = 0;
  std::int64_t steps = 0;
  std::int64_t decisions = 0;
  for (auto _ : state) {
    EpisodeParams ep;
    ep.seed = ++seed;
    const EpisodeRecord r = runEpisode(truth, start, *planner, ep);
    steps += r.steps;
    decisions += r.decisions;
  }
  const auto it = static_cast<double>(state.iterations());
  state.counters["episodes/s"] = benchmark::Counter(it, benchmark::Counter::kIsRate);
  state.counters["steps/episode"] = static_cast<double>(steps) / it;
  state.counters["decisions/episode"] = static_cast<double>(decisions) / it;
}

}  // namespace

// Reported time = mean time of one decision [us].
// Iterations are fixed: with manual time, a time budget would run thousands of
// whole episodes.
BENCHMARK_CAPTURE(BM_Decision, paper, std::string("paper"), false)
    ->Args({50, 15})
    ->UseManualTime()
    ->Iterations(40)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Decision, paper, std::string("paper"), false)
    ->Args({150, 15})
    ->UseManualTime()
    ->Iterations(3)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Decision, paper_n, std::string("paper"), false)
    ->ArgsProduct({{500}, {5, 15, 45}})
    ->UseManualTime()
    ->Iterations(1)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Decision, paper_reference, std::string("paper"), true)
    ->Args({50, 15})
    ->UseManualTime()
    ->Iterations(10)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Decision, nearest, std::string("nearest"), false)
    ->Args({50, 15})
    ->UseManualTime()
    ->Iterations(40)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Episode, paper, std::string("paper"))
    ->Arg(50)
    ->Arg(150)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Episode, cost_utility, std::string("cost-utility"))
    ->Arg(50)
    ->Unit(benchmark::kMillisecond);
