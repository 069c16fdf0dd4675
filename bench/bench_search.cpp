// Search benchmarks: A* and the multi-goal search on the Moving AI maps (with
// their scenario problems) and on seeded random-rectangle maps. Each reports
// `expansions_per_s`, the rate of nodes expanded.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <filesystem>
#include <map>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "scout/grid/random_rectangles.hpp"
#include "scout/io/map_file.hpp"
#include "scout/search/astar.hpp"
#include "scout/search/multi_goal.hpp"
#include "scout/search/passability.hpp"
#include "scout/search/scenario.hpp"

namespace {

using scout::Cell;
using scout::Connectivity;
namespace search = scout::search;

// Goals per multi-goal run: about what the planner asks for per decision.
constexpr std::size_t kGoalsPerRun = 15;

struct Problem {
  Cell start;
  Cell goal;
};

struct Workload {
  search::PassabilityGrid passable;
  std::vector<Problem> problems;
};

// A Moving AI map with the problems of its scenario file, loaded once.
const Workload& movingAi(const std::string& map, const std::string& scen) {
  static std::map<std::string, Workload> cache;
  auto [it, inserted] = cache.try_emplace(map);
  if (inserted) {
    const std::filesystem::path dir = std::filesystem::path(SCOUT_DATA_DIR) / "movingai";
    it->second.passable = search::makePassability(scout::io::readMovingAiMap(dir / map),
                                                  search::UnknownPolicy::Blocked);
    for (const search::Scenario& s : search::readScenarios(dir / scen)) {
      it->second.problems.push_back({s.start, s.goal});
    }
  }
  return it->second;
}

// A random-rectangles map (the paper's generator, fixed seed) with random
// problems between free cells.
const Workload& randomMap(int size) {
  static std::map<int, Workload> cache;
  auto [it, inserted] = cache.try_emplace(size);
  if (inserted) {
    scout::RandomRectanglesParams params;
    params.width = size;
    params.height = size;
    params.density_min = 0.2;
    params.density_max = 0.2;
    it->second.passable = search::makePassability(scout::generateRandomRectangles(params, 42));
    const search::PassabilityGrid& grid = it->second.passable;
    std::mt19937_64 rng(7);
    const auto free_cell = [&] {
      for (;;) {
        const Cell c{static_cast<int>(rng() % static_cast<std::uint64_t>(size)),
                     static_cast<int>(rng() % static_cast<std::uint64_t>(size))};
        if (grid(c) != 0) return c;
      }
    };
    for (int i = 0; i < 256; ++i) it->second.problems.push_back({free_cell(), free_cell()});
  }
  return it->second;
}

void setRate(benchmark::State& state, std::size_t expansions, std::size_t searches) {
  state.counters["expansions_per_s"] =
      benchmark::Counter(static_cast<double>(expansions), benchmark::Counter::kIsRate);
  state.counters["expansions_per_search"] =
      benchmark::Counter(static_cast<double>(expansions) / static_cast<double>(searches));
}

// One A* per iteration, cycling through the workload's problems.
void runAStar(benchmark::State& state, const Workload& work, Connectivity connectivity) {
  search::AStar astar(search::SearchOptions{connectivity});
  search::PathResult result;
  std::size_t next = 0;
  std::size_t expansions = 0;
  std::size_t searches = 0;
  for (auto _ : state) {
    const Problem& p = work.problems[next];
    next = (next + 1) % work.problems.size();
    astar.find(work.passable, p.start, p.goal, result);
    benchmark::DoNotOptimize(result.length);
    expansions += astar.expansions();
    ++searches;
  }
  setRate(state, expansions, searches);
}

// One multi-goal run per iteration: a problem's start and the goals of the
// next kGoalsPerRun problems, with the paths built as the planner does.
void runMultiGoal(benchmark::State& state, const Workload& work, Connectivity connectivity) {
  search::MultiGoalSearch multi(search::SearchOptions{connectivity});
  std::vector<Cell> goals;
  std::vector<Cell> path;
  std::size_t next = 0;
  std::size_t expansions = 0;
  std::size_t searches = 0;
  for (auto _ : state) {
    goals.clear();
    for (std::size_t k = 0; k < kGoalsPerRun; ++k) {
      goals.push_back(work.problems[(next + k) % work.problems.size()].goal);
    }
    const Cell start = work.problems[next].start;
    next = (next + 1) % work.problems.size();
    expansions += multi.run(work.passable, start, goals);
    for (std::size_t k = 0; k < goals.size(); ++k) {
      if (multi.length(k) < 0.0) continue;
      path.clear();
      multi.appendPath(goals[k], path);
      benchmark::DoNotOptimize(path.data());
    }
    ++searches;
  }
  setRate(state, expansions, searches);
}

void BM_AStarMovingAi(benchmark::State& state, const char* map, const char* scen) {
  runAStar(state, movingAi(map, scen), Connectivity::Eight);
}
void BM_MultiGoalMovingAi(benchmark::State& state, const char* map, const char* scen) {
  runMultiGoal(state, movingAi(map, scen), Connectivity::Eight);
}
void BM_AStarRandom(benchmark::State& state, int size, Connectivity connectivity) {
  runAStar(state, randomMap(size), connectivity);
}
void BM_MultiGoalRandom(benchmark::State& state, int size, Connectivity connectivity) {
  runMultiGoal(state, randomMap(size), connectivity);
}

#define SCOUT_MOVINGAI_BENCH(name, map)                        \
  BENCHMARK_CAPTURE(BM_AStarMovingAi, name, map, map ".scen"); \
  BENCHMARK_CAPTURE(BM_MultiGoalMovingAi, name, map, map ".scen")

SCOUT_MOVINGAI_BENCH(random512_20_0, "random512-20-0.map");
SCOUT_MOVINGAI_BENCH(maze512_32_9, "maze512-32-9.map");
SCOUT_MOVINGAI_BENCH(room8_000, "8room_000.map");
SCOUT_MOVINGAI_BENCH(AR0500SR, "AR0500SR.map");
SCOUT_MOVINGAI_BENCH(Berlin_0_256, "Berlin_0_256.map");

BENCHMARK_CAPTURE(BM_AStarRandom, rect150_four, 150, Connectivity::Four);
BENCHMARK_CAPTURE(BM_AStarRandom, rect150_eight, 150, Connectivity::Eight);
BENCHMARK_CAPTURE(BM_AStarRandom, rect1000_four, 1000, Connectivity::Four);
BENCHMARK_CAPTURE(BM_AStarRandom, rect1000_eight, 1000, Connectivity::Eight);
BENCHMARK_CAPTURE(BM_MultiGoalRandom, rect150_four, 150, Connectivity::Four);
BENCHMARK_CAPTURE(BM_MultiGoalRandom, rect150_eight, 150, Connectivity::Eight);
BENCHMARK_CAPTURE(BM_MultiGoalRandom, rect1000_four, 1000, Connectivity::Four);
BENCHMARK_CAPTURE(BM_MultiGoalRandom, rect1000_eight, 1000, Connectivity::Eight);

}  // namespace
