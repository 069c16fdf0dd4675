// Every Moving AI benchmark problem in the shared data: the A* length must equal
// the published optimal length (8-connected, diagonal sqrt(2), no corner cutting).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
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

TEST(MovingAiBenchmarkTest, AStarMatchesEveryOptimalLength) {
  AStar astar(SearchOptions{Connectivity::Eight});
  PathResult result;
  for (const auto& [map_path, scen_path] : benchmarkPairs()) {
    SCOPED_TRACE(scen_path.filename().string());
    const PassabilityGrid passable =
        makePassability(io::readMovingAiMap(map_path), UnknownPolicy::Blocked);
    const std::vector<Scenario> scenarios = readScenarios(scen_path);
    ASSERT_FALSE(scenarios.empty());
    std::size_t matched = 0;
    for (const Scenario& s : scenarios) {
      ASSERT_EQ(s.width, passable.width()) << "line " << s.line;
      ASSERT_EQ(s.height, passable.height()) << "line " << s.line;
      astar.find(passable, s.start, s.goal, result);
      const double tolerance = kRelativeTolerance * std::max(1.0, s.optimal_length);
      if (result.found() && std::abs(result.length - s.optimal_length) <= tolerance) {
        ++matched;
      } else {
        ADD_FAILURE() << scen_path.filename().string() << " line " << s.line << ": "
                      << toString(result.status) << ", length " << result.length << ", expected "
                      << s.optimal_length;
      }
    }
    EXPECT_EQ(matched, scenarios.size());
  }
}

}  // namespace
}  // namespace scout::search
