// `scout path`: runs every problem of a Moving AI scenario file on its map and
// checks the lengths the search finds against the optimal lengths listed.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "commands.hpp"
#include "scout/core/error.hpp"
#include "scout/grid/cell.hpp"
#include "scout/io/map_file.hpp"
#include "scout/search/astar.hpp"
#include "scout/search/multi_goal.hpp"
#include "scout/search/passability.hpp"
#include "scout/search/scenario.hpp"

namespace scout::cli {
namespace {

// Scenario files print lengths to about six significant digits.
constexpr double kRelativeTolerance = 1e-5;

struct PathOptions {
  std::string map;
  std::string scen;
  int connectivity = 8;
  bool multi = false;
};

// Relative tolerance, absolute for expected lengths below 1 (length 0 occurs).
bool lengthMatches(double expected, double got) {
  return std::abs(got - expected) <= kRelativeTolerance * std::max(1.0, std::abs(expected));
}

std::string formatLength(double length) {
  if (length < 0.0) return "no path";
  std::ostringstream out;
  out.precision(10);
  out << length;
  return out.str();
}

// Lengths per scenario, negative when no path: one A* per problem, or with
// `multi` one MultiGoalSearch per distinct start.
std::vector<double> solve(const search::PassabilityGrid& passable,
                          const std::vector<search::Scenario>& scenarios,
                          const search::SearchOptions& options, bool multi) {
  std::vector<double> lengths(scenarios.size(), -1.0);
  if (!multi) {
    search::AStar astar(options);
    search::PathResult result;
    for (std::size_t i = 0; i < scenarios.size(); ++i) {
      astar.find(passable, scenarios[i].start, scenarios[i].goal, result);
      if (result.found()) lengths[i] = result.length;
    }
    return lengths;
  }
  std::map<std::pair<int, int>, std::vector<std::size_t>> by_start;
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    by_start[{scenarios[i].start.x, scenarios[i].start.y}].push_back(i);
  }
  search::MultiGoalSearch multi_goal(options);
  std::vector<Cell> goals;
  for (const auto& [start, members] : by_start) {
    goals.clear();
    for (const std::size_t i : members) goals.push_back(scenarios[i].goal);
    multi_goal.run(passable, Cell{start.first, start.second}, goals);
    for (std::size_t k = 0; k < members.size(); ++k) lengths[members[k]] = multi_goal.length(k);
  }
  return lengths;
}

int runPath(const PathOptions& options) {
  if (options.connectivity != 4 && options.connectivity != 8) {
    throw ParameterError("--connectivity", std::to_string(options.connectivity), "4 or 8");
  }
  const Grid<CellState> cells = io::readMovingAiMap(options.map);
  const std::vector<search::Scenario> scenarios = search::readScenarios(options.scen);
  for (const search::Scenario& s : scenarios) {
    if (s.width != cells.width() || s.height != cells.height()) {
      throw ParseError(options.scen, s.line,
                       "scenario for a " + std::to_string(s.width) + " x " +
                           std::to_string(s.height) + " map, but " + options.map + " is " +
                           std::to_string(cells.width()) + " x " + std::to_string(cells.height()));
    }
  }
  // Moving AI maps have no unknown cells, so the policy does not matter.
  const search::PassabilityGrid passable =
      search::makePassability(cells, search::UnknownPolicy::Blocked);
  search::SearchOptions search_options;
  search_options.connectivity =
      options.connectivity == 4 ? Connectivity::Four : Connectivity::Eight;
  const std::vector<double> lengths = solve(passable, scenarios, search_options, options.multi);

  std::size_t matched = 0;
  double max_abs_error = 0.0;
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    const search::Scenario& s = scenarios[i];
    const double got = lengths[i];
    const double error =
        got < 0.0 ? std::numeric_limits<double>::infinity() : std::abs(got - s.optimal_length);
    max_abs_error = std::max(max_abs_error, error);
    if (got >= 0.0 && lengthMatches(s.optimal_length, got)) {
      ++matched;
      continue;
    }
    std::cout << "line " << s.line << ": start " << s.start << ", goal " << s.goal << ": expected "
              << formatLength(s.optimal_length) << ", got " << formatLength(got) << '\n';
  }
  std::cout << "scenarios: " << scenarios.size() << ", matched: " << matched
            << ", max_abs_error: " << max_abs_error << '\n';
  return matched == scenarios.size() ? 0 : 1;
}

}  // namespace

void addPathCommand(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<PathOptions>();
  CLI::App* command = app.add_subcommand(
      "path", "Check shortest-path lengths against a Moving AI scenario file (.scen)");
  // Files and values are checked by runPath, so that bad input throws
  // scout::Error and exits with 2 like every other bad input.
  command->add_option("--map", options->map, "Moving AI map (.map)")->required();
  command->add_option("--scen", options->scen, "Moving AI scenario file (.scen)")->required();
  command
      ->add_option("--connectivity", options->connectivity,
                   "4 or 8 (8: diagonal steps cost sqrt(2), no corner cutting)")
      ->capture_default_str();
  command->add_flag("--multi", options->multi,
                    "Use one multi-goal search per distinct start instead of one A* per problem");
  command->callback([options, &exit_code] { exit_code = runPath(*options); });
}

}  // namespace scout::cli
