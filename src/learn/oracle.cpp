#include "scout/learn/oracle.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "scout/core/error.hpp"
#include "scout/core/random.hpp"
#include "scout/core/worker_pool.hpp"
#include "scout/frontier/frontier.hpp"
#include "scout/grid/motion.hpp"
#include "scout/search/multi_goal.hpp"
#include "scout/search/passability.hpp"
#include "scout/search/path.hpp"
#include "scout/world/coverage.hpp"

namespace scout::learn {

const char* toString(OracleObjective objective) noexcept {
  return objective == OracleObjective::Gain ? "gain" : "full";
}

OracleObjective parseOracleObjective(const std::string& name) {
  if (name == "gain") return OracleObjective::Gain;
  if (name == "full") return OracleObjective::Full;
  throw ParameterError("objective", name, "one of: gain, full");
}

void OracleParams::validate() const {
  requireInRange("T (look-ahead)", horizon, 1, 8);
  requireInRange("oracle alpha", alpha, 0.0, 1e6);
  requireInRange("oracle beta", beta, 0.0, 1e6);
  requireInRange("oracle threads", threads, 1, 256);
  requireInRange("oracle samples", samples, 1, 1024);
  sampling.validate();
  sensor.validate(connectivity);
  if (sensor.shape == SensorShape::Laser) {
    // The oracle's sweeps do not know the heading the agent arrives with.
    throw ParameterError("oracle sensor", "laser", "square or circle");
  }
}

struct Oracle::World {
  search::PassabilityGrid passable;
  CoverageTarget target;
  Footprint footprint;
  /// Without occlusion, a step along direction d (index (dy+1)*3 + dx+1) sees
  /// only these offsets for the first time (the footprint's leading edge).
  std::vector<std::vector<Cell>> leading_edge;
  explicit World(const SensorModel& sensor) : footprint(sensor) {}
};

namespace {

// One depth of the tree: the children of the node being expanded there. Kept
// per depth, so a child's expansion does not overwrite its parent's lists.
struct Level {
  search::MultiGoalSearch search;
  std::vector<Cell> frontier;
  std::vector<Cell> sampled;
  std::vector<Cell> path;
  std::vector<Cell> points;          // reachable children, in goal order
  std::vector<double> h1;            // [cells]
  std::vector<double> h2;            // [steps]
  std::vector<std::uint32_t> fresh;  // newly explored cells of all children, concatenated
  std::vector<std::size_t> begin;    // child i's cells: fresh[begin[i] .. begin[i + 1])
  explicit Level(Connectivity connectivity) : search(search::SearchOptions{connectivity}) {}
};

}  // namespace

struct Oracle::Workspace {
  Mask mask;
  std::size_t covered = 0;  // explored cells of C in `mask`
  Grid<std::uint32_t> stamp;
  std::uint32_t generation = 0;
  std::vector<Level> levels;
  std::uint64_t nodes = 0;
};

namespace {

class Expander {
 public:
  Expander(const OccupancyGrid& truth, const OracleParams& params,
           const search::PassabilityGrid& passable, const CoverageTarget& target,
           const Footprint& footprint, const std::vector<std::vector<Cell>>& leading_edge,
           Oracle::Workspace& ws)
      : truth_(truth),
        params_(params),
        passable_(passable),
        target_(target),
        footprint_(footprint),
        leading_edge_(leading_edge),
        ws_(ws) {}

  // Fills `level` with the reachable goals, their H1, H2 and fresh cells.
  void expand(Level& level, Cell agent, std::span<const Cell> goals) {
    level.points.clear();
    level.h1.clear();
    level.h2.clear();
    level.fresh.clear();
    level.begin.assign(1, 0);
    level.search.run(passable_, agent, goals);
    for (std::size_t i = 0; i < goals.size(); ++i) {
      if (level.search.length(i) < 0) continue;
      level.path.clear();
      level.search.appendPath(goals[i], level.path);
      if (++ws_.generation == 0) {  // wrapped: clear the stamps once every 2^32 children
        ws_.stamp.fill(0);
        ws_.generation = 1;
      }
      const std::size_t before = level.fresh.size();
      sweep(level.path, level.fresh);
      level.points.push_back(goals[i]);
      level.h1.push_back(static_cast<double>(level.fresh.size() - before));
      level.h2.push_back(search::pathLength(agent, level.path));
      level.begin.push_back(level.fresh.size());
    }
  }

  double reward(const Level& level, std::size_t i) const {
    if (params_.objective == OracleObjective::Gain) return level.h1[i];
    return params_.alpha * level.h1[i] - params_.beta * level.h2[i];
  }

  void apply(const Level& level, std::size_t i) {
    for (std::size_t j = level.begin[i]; j < level.begin[i + 1]; ++j) {
      const std::uint32_t c = level.fresh[j];
      ws_.mask[c] = 1;
      ws_.covered += target_.coverable[c];
    }
  }
  void undo(const Level& level, std::size_t i) {
    for (std::size_t j = level.begin[i]; j < level.begin[i + 1]; ++j) {
      const std::uint32_t c = level.fresh[j];
      ws_.mask[c] = 0;
      ws_.covered -= target_.coverable[c];
    }
  }

  double value(Cell agent, int t, std::uint64_t seed, std::size_t depth) {
    if (t == 0 || ws_.covered >= target_.coverable_count) return 0;
    Level& level = ws_.levels[depth];
    ++ws_.nodes;
    level.frontier.clear();
    sobelFrontier(ws_.mask, truth_, agent, level.frontier);
    if (level.frontier.empty()) plainFrontier(ws_.mask, truth_, agent, level.frontier);
    if (level.frontier.empty()) return 0;
    Rng rng(seed);
    sampleFrontier(level.frontier, agent, params_.sampling, rng, level.sampled);
    expand(level, agent, level.sampled);
    if (level.points.empty() && level.sampled.size() < level.frontier.size()) {
      expand(level, agent, level.frontier);
    }
    if (level.points.empty()) return 0;
    double best = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < level.points.size(); ++i) {
      double v = reward(level, i);
      if (t > 1) {
        apply(level, i);
        v += value(level.points[i], t - 1, deriveSeed(seed, i), depth + 1);
        undo(level, i);
      }
      best = std::max(best, v);
    }
    return best;
  }

 private:
  // Lists the cells a walk along `path` explores for the first time: the
  // first step scans the whole footprint, later ones (without occlusion) only
  // the leading edge, since the rest was seen from the previous cell.
  void sweep(const std::vector<Cell>& path, std::vector<std::uint32_t>& out) {
    const Mask& mask = ws_.mask;
    const int w = mask.width();
    const int h = mask.height();
    const std::uint32_t gen = ws_.generation;
    const auto visit = [&](Cell v) {
      const std::size_t j = mask.index(v);
      if (mask[j] || ws_.stamp[j] == gen) return;
      ws_.stamp[j] = gen;
      out.push_back(static_cast<std::uint32_t>(j));
    };
    const auto blocked = [this](Cell v) { return truth_(v) == CellState::Occupied; };
    for (std::size_t s = 0; s < path.size(); ++s) {
      const Cell step = path[s];
      if (s == 0 || leading_edge_.empty()) {
        footprint_.forEachVisible(w, h, step, s == 0 ? kInitialHeading : step - path[s - 1],
                                  blocked, visit);
        continue;
      }
      const Cell d = step - path[s - 1];
      for (const Cell o : leading_edge_[static_cast<std::size_t>((d.y + 1) * 3 + d.x + 1)]) {
        const Cell v = step + o;
        if (v.x >= 0 && v.y >= 0 && v.x < w && v.y < h) visit(v);
      }
    }
  }

  const OccupancyGrid& truth_;
  const OracleParams& params_;
  const search::PassabilityGrid& passable_;
  const CoverageTarget& target_;
  const Footprint& footprint_;
  const std::vector<std::vector<Cell>>& leading_edge_;
  Oracle::Workspace& ws_;
};

void checkMask(const OccupancyGrid& truth, const Mask& mask) {
  if (mask.width() != truth.width() || mask.height() != truth.height()) {
    throw ParameterError(
        "oracle mask size", std::to_string(mask.width()) + " x " + std::to_string(mask.height()),
        "the true map's " + std::to_string(truth.width()) + " x " + std::to_string(truth.height()));
  }
}

}  // namespace

Oracle::Oracle(const OccupancyGrid& truth, Cell start, const OracleParams& params)
    : truth_(truth), params_(params) {
  params_.validate();
  if (!truth.contains(start) || truth(start) != CellState::Free) {
    std::ostringstream cell;
    cell << start;
    throw ParameterError("oracle start", cell.str(), "a free cell of the true map");
  }
  world_ = std::make_unique<World>(params_.sensor);
  world_->passable = search::makePassability(truth, search::UnknownPolicy::Blocked);
  world_->target = coverageTarget(truth, start, params_.connectivity);
  if (!params_.sensor.castsRays()) {
    const auto& offsets = world_->footprint.offsets();
    const auto inFootprint = [&offsets](Cell o) {
      return std::find(offsets.begin(), offsets.end(), o) != offsets.end();
    };
    world_->leading_edge.resize(9);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        auto& edge = world_->leading_edge[static_cast<std::size_t>((dy + 1) * 3 + dx + 1)];
        for (const Cell o : offsets) {
          if (!inFootprint(o + Cell{dx, dy})) edge.push_back(o);
        }
      }
    }
  }
}

Oracle::~Oracle() = default;

Oracle::Workspace& Oracle::workspace(std::size_t worker) {
  while (workspaces_.size() <= worker) {
    auto ws = std::make_unique<Workspace>();
    ws->stamp = Grid<std::uint32_t>(truth_.width(), truth_.height(), 0);
    // Depth 0 holds the travel to the labelled point, depths 1 .. T the tree.
    for (int d = 0; d <= params_.horizon + 1; ++d) ws->levels.emplace_back(params_.connectivity);
    workspaces_.push_back(std::move(ws));
  }
  return *workspaces_[worker];
}

std::uint64_t Oracle::nodes() const noexcept {
  std::uint64_t n = 0;
  for (const auto& ws : workspaces_) n += ws->nodes;
  return n;
}

namespace {

void load(Oracle::Workspace& ws, const Mask& mask, const CoverageTarget& target) {
  ws.mask = mask;
  ws.covered = coveredCount(mask, target);
}

}  // namespace

double Oracle::value(const Mask& mask, Cell agent, int t, std::uint64_t seed) {
  checkMask(truth_, mask);
  requireInRange("t", t, 0, params_.horizon);
  Workspace& ws = workspace(0);
  load(ws, mask, world_->target);
  Expander ex(truth_, params_, world_->passable, world_->target, world_->footprint,
              world_->leading_edge, ws);
  return ex.value(agent, t, seed, 1);
}

double Oracle::label(const Mask& mask, Cell agent, Cell point, std::uint64_t seed) {
  checkMask(truth_, mask);
  return labelOne(workspace(0), mask, agent, point, seed);
}

double Oracle::labelOne(Workspace& ws, const Mask& mask, Cell agent, Cell point,
                        std::uint64_t seed) {
  load(ws, mask, world_->target);
  Expander ex(truth_, params_, world_->passable, world_->target, world_->footprint,
              world_->leading_edge, ws);
  Level& travel = ws.levels[0];
  ex.expand(travel, agent, std::span<const Cell>(&point, 1));
  if (travel.points.empty()) return std::numeric_limits<double>::quiet_NaN();
  ex.apply(travel, 0);
  if (params_.samples == 1) return ex.value(point, params_.horizon, seed, 1);
  double sum = 0;
  for (int m = 0; m < params_.samples; ++m) {
    sum += ex.value(point, params_.horizon, deriveSeed(seed, static_cast<std::uint64_t>(m)), 1);
  }
  return sum / params_.samples;
}

void Oracle::labelAll(const Mask& mask, Cell agent, std::span<const Cell> points,
                      std::uint64_t seed, std::span<double> labels) {
  checkMask(truth_, mask);
  if (labels.size() != points.size()) {
    throw ParameterError("oracle labels size", std::to_string(labels.size()),
                         std::to_string(points.size()) + " (one per point)");
  }
  const std::size_t workers = std::min(points.size(), static_cast<std::size_t>(params_.threads));
  for (std::size_t w = 0; w < workers; ++w) workspace(w);
  const auto one = [&](Workspace& ws, std::size_t i) {
    labels[i] = labelOne(ws, mask, agent, points[i], deriveSeed(seed, i));
  };
  parallelFor(points.size(), workers,
              [&](std::size_t worker, std::size_t i) { one(*workspaces_[worker], i); });
}

}  // namespace scout::learn
