// The reference oracle: the recursion of oracle.hpp written as plainly as
// possible (a mask copy per child, A* per child, a full scan at every path
// cell), so that tests can check the fast Oracle against it exactly.
#include <limits>
#include <sstream>

#include "scout/core/error.hpp"
#include "scout/core/random.hpp"
#include "scout/frontier/frontier.hpp"
#include "scout/grid/motion.hpp"
#include "scout/learn/oracle.hpp"
#include "scout/search/astar.hpp"
#include "scout/search/passability.hpp"
#include "scout/world/coverage.hpp"

namespace scout::learn {

OracleStep referenceStep(const OccupancyGrid& truth, const OracleParams& params, Mask& mask,
                         Cell agent, Cell point) {
  const search::PassabilityGrid passable =
      search::makePassability(truth, search::UnknownPolicy::Blocked);
  search::AStar astar(search::SearchOptions{params.connectivity});
  const search::PathResult found = astar.find(passable, agent, point);
  OracleStep step;
  if (!found.found()) return step;
  step.reachable = true;
  const Footprint footprint(params.sensor);
  const auto blocked = [&truth](Cell c) { return truth(c) == CellState::Occupied; };
  std::int64_t cardinal = 0;
  std::int64_t diagonal = 0;
  Cell from = agent;
  for (const Cell at : found.path) {
    const Cell d = at - from;
    (d.x != 0 && d.y != 0 ? diagonal : cardinal) += 1;
    from = at;
    footprint.forEachVisible(truth.width(), truth.height(), at, d, blocked, [&](Cell c) {
      if (mask(c)) return;
      mask(c) = 1;
      step.h1 += 1;
    });
  }
  step.h2 = static_cast<double>(cardinal) + kSqrt2 * static_cast<double>(diagonal);
  return step;
}

namespace {

double referenceValue(const OccupancyGrid& truth, const CoverageTarget& target,
                      const OracleParams& params, const Mask& mask, Cell agent, int t,
                      std::uint64_t seed) {
  if (t == 0 || coveredCount(mask, target) >= target.coverable_count) return 0;
  std::vector<Cell> frontier;
  sobelFrontier(mask, truth, agent, frontier);
  if (frontier.empty()) plainFrontier(mask, truth, agent, frontier);
  if (frontier.empty()) return 0;
  Rng rng(seed);
  const std::vector<Cell> sampled = sampleFrontier(frontier, agent, params.sampling, rng);
  struct Child {
    Cell point;
    OracleStep step;
    Mask mask;
  };
  std::vector<Child> children;
  const auto tryAll = [&](const std::vector<Cell>& points) {
    for (const Cell p : points) {
      Mask m = mask;
      const OracleStep step = referenceStep(truth, params, m, agent, p);
      if (step.reachable) children.push_back({p, step, std::move(m)});
    }
  };
  tryAll(sampled);
  if (children.empty() && sampled.size() < frontier.size()) tryAll(frontier);
  if (children.empty()) return 0;
  double best = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < children.size(); ++i) {
    const Child& c = children[i];
    const double r = params.objective == OracleObjective::Gain
                         ? c.step.h1
                         : params.alpha * c.step.h1 - params.beta * c.step.h2;
    const double v =
        referenceValue(truth, target, params, c.mask, c.point, t - 1, deriveSeed(seed, i));
    best = std::max(best, r + v);
  }
  return best;
}

}  // namespace

double referenceLabel(const OccupancyGrid& truth, Cell start, const OracleParams& params,
                      const Mask& mask, Cell agent, Cell point, std::uint64_t seed) {
  params.validate();
  if (!truth.contains(start) || truth(start) != CellState::Free) {
    std::ostringstream cell;
    cell << start;
    throw ParameterError("oracle start", cell.str(), "a free cell of the true map");
  }
  const CoverageTarget target = coverageTarget(truth, start, params.connectivity);
  Mask after = mask;
  const OracleStep travel = referenceStep(truth, params, after, agent, point);
  if (!travel.reachable) return std::numeric_limits<double>::quiet_NaN();
  if (params.samples == 1)
    return referenceValue(truth, target, params, after, point, params.horizon, seed);
  double sum = 0;
  for (int m = 0; m < params.samples; ++m) {
    sum += referenceValue(truth, target, params, after, point, params.horizon,
                          deriveSeed(seed, static_cast<std::uint64_t>(m)));
  }
  return sum / params.samples;
}

}  // namespace scout::learn
