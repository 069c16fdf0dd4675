// The Moving AI benchmark problems in the shared data: A* and multi-goal lengths
// must equal the published optimal lengths (8-connected, diagonal sqrt(2), no
// corner cutting).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "scout/io/map_file.hpp"
#include "scout/search/astar.hpp"
#include "scout/search/multi_goal.hpp"
#include "scout/search/passability.hpp"
#include "scout/search/scenario.hpp"

namespace scout::search {
namespace {

namespace fs = std::filesystem;

// The files print lengths to about six significant digits.
constexpr double kRelativeTolerance = 1e-5;

// (map, scenario file) pairs: MAP.map.scen belongs to MAP.map; the two
// *-even-1.scen files name their map in every line.
std::vector<std::pair<fs::path, fs::path>> benchmarkPairs() {
  const fs::path dir = fs::path(SCOUT_DATA_DIR) / "movingai";
  std::vector<std::pair<fs::path, fs::path>> pairs;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const fs::path scen = entry.path();
    if (scen.extension() != ".scen") continue;
    const std::string name = scen.filename().string();
    const std::string even_suffix = "-even-1.scen";
    fs::path map;
    if (name.size() > even_suffix.size() &&
        name.compare(name.size() - even_suffix.size(), even_suffix.size(), even_suffix) == 0) {
      map = dir / (name.substr(0, name.size() - even_suffix.size()) + ".map");
    } else {
      map = dir / scen.stem();  // "X.map.scen" -> "X.map"
    }
    pairs.emplace_back(map, scen);
  }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

TEST(MovingAiBenchmarkTest, AllDataPresent) {
  const auto pairs = benchmarkPairs();
  EXPECT_EQ(pairs.size(), 9u);
  for (const auto& [map, scen] : pairs) EXPECT_TRUE(fs::exists(map)) << map;
}

bool lengthMatches(double expected, double got) {
  return std::abs(got - expected) <= kRelativeTolerance * std::max(1.0, expected);
}

// At most `cap` problems, evenly spread (the files are sorted by bucket, so every
// range of lengths is represented); all of them when cap is 0.
std::vector<Scenario> spread(std::vector<Scenario> all, std::size_t cap) {
  if (cap == 0 || all.size() <= cap) return all;
  std::vector<Scenario> some;
  const std::size_t stride = (all.size() + cap - 1) / cap;
  for (std::size_t i = 0; i < all.size(); i += stride) some.push_back(all[i]);
  return some;
}

// A* for every problem, and one MultiGoalSearch per distinct start for all the
// goals of that start: both must give the optimal lengths.
void checkBenchmark(std::size_t cap) {
  AStar astar(SearchOptions{Connectivity::Eight});
  MultiGoalSearch multi(SearchOptions{Connectivity::Eight});
  PathResult result;
  for (const auto& [map_path, scen_path] : benchmarkPairs()) {
    const std::string name = scen_path.filename().string();
    SCOPED_TRACE(name);
    const PassabilityGrid passable =
        makePassability(io::readMovingAiMap(map_path), UnknownPolicy::Blocked);
    const std::vector<Scenario> scenarios = spread(readScenarios(scen_path), cap);
    ASSERT_FALSE(scenarios.empty());
    std::map<std::pair<int, int>, std::vector<const Scenario*>> by_start;
    std::size_t matched = 0;
    for (const Scenario& s : scenarios) {
      ASSERT_EQ(s.width, passable.width()) << "line " << s.line;
      ASSERT_EQ(s.height, passable.height()) << "line " << s.line;
      by_start[{s.start.x, s.start.y}].push_back(&s);
      astar.find(passable, s.start, s.goal, result);
      if (result.found() && lengthMatches(s.optimal_length, result.length)) {
        ++matched;
      } else {
        ADD_FAILURE() << name << " line " << s.line << ": A* " << toString(result.status)
                      << ", length " << result.length << ", expected " << s.optimal_length;
      }
    }
    EXPECT_EQ(matched, scenarios.size());

    std::vector<Cell> goals;
    for (const auto& [start, members] : by_start) {
      goals.clear();
      for (const Scenario* s : members) goals.push_back(s->goal);
      multi.run(passable, Cell{start.first, start.second}, goals);
      for (std::size_t k = 0; k < members.size(); ++k) {
        EXPECT_TRUE(lengthMatches(members[k]->optimal_length, multi.length(k)))
            << name << " line " << members[k]->line << ": multi-goal length " << multi.length(k)
            << ", expected " << members[k]->optimal_length;
      }
    }
  }
}

// Every problem of the small files and an even spread of at most 200 of each
// large one (maze512-32-9 alone has 8010 problems, about a minute of A*).
TEST(MovingAiBenchmarkTest, OptimalLengths) { checkBenchmark(200); }

// Every problem of every file. Run with --gtest_also_run_disabled_tests, or
// `scout path` per map for the same check from the command line.
TEST(MovingAiBenchmarkTest, DISABLED_EveryOptimalLength) { checkBenchmark(0); }

}  // namespace
}  // namespace scout::search
