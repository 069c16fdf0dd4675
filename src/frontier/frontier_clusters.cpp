#include "scout/frontier/frontier_clusters.hpp"

#include <cmath>
#include <limits>

#include "scout/grid/motion.hpp"

namespace scout {
namespace {

bool isFree(const Grid<CellState>& known, Cell c) {
  return known.contains(c) && known(c) == CellState::Free;
}

// explore_lite's isNewFrontierCell without the "not yet in a cluster" test:
// unknown, with a free 4-neighbour.
bool isFrontierCell(const Grid<CellState>& known, Cell c) {
  if (!known.contains(c) || known(c) != CellState::Unknown) return false;
  for (const Cell d : kCardinalOffsets) {
    if (isFree(known, c + d)) return true;
  }
  return false;
}

void fit(Grid<std::uint32_t>& grid, const Grid<CellState>& known) {
  if (grid.width() != known.width() || grid.height() != known.height()) {
    grid = Grid<std::uint32_t>(known.width(), known.height(), 0);
  }
}

}  // namespace

void FrontierClusterSearch::run(const Grid<CellState>& known, Cell agent,
                                std::vector<FrontierCluster>& out) {
  out.clear();
  fit(reached_, known);
  fit(clustered_, known);
  fit(approached_, known);
  if (++stamp_ == 0) {  // the counter wrapped: old stamps could match again
    reached_.fill(0);
    clustered_.fill(0);
    stamp_ = 1;
  }
  if (!isFree(known, agent)) return;
  // The flood over known free cells, 4-connected (searchFrom's outer loop).
  flood_.clear();
  flood_.push_back(static_cast<std::uint32_t>(known.index(agent)));
  reached_(agent) = stamp_;
  for (std::size_t head = 0; head < flood_.size(); ++head) {
    const Cell c = known.cell(flood_[head]);
    for (const Cell d : kCardinalOffsets) {
      const Cell n = c + d;
      if (isFree(known, n) && reached_(n) != stamp_) {
        reached_(n) = stamp_;
        flood_.push_back(static_cast<std::uint32_t>(known.index(n)));
      }
    }
  }
  // The clusters, in the order the flood meets them. The flood order does not
  // depend on the clusters (a frontier cell is never free), so meeting them
  // after the flood gives explore_lite's order, and the reached set is whole
  // when the approach cells are collected.
  for (const std::uint32_t index : flood_) {
    const Cell c = known.cell(index);
    for (const Cell d : kCardinalOffsets) {
      const Cell n = c + d;
      if (!isFrontierCell(known, n) || clustered_(n) == stamp_) continue;
      grow(known, n, agent, out.emplace_back());
    }
  }
}

void FrontierClusterSearch::grow(const Grid<CellState>& known, Cell seed, Cell agent,
                                 FrontierCluster& cluster) {
  if (++approach_stamp_ == 0) {
    approached_.fill(0);
    approach_stamp_ = 1;
  }
  const std::uint32_t own = approach_stamp_;
  const auto add = [&](Cell c) {
    clustered_(c) = stamp_;
    cluster.cells.push_back(c);
    growth_.push_back(static_cast<std::uint32_t>(known.index(c)));
  };
  growth_.clear();
  add(seed);
  for (std::size_t head = 0; head < growth_.size(); ++head) {
    const Cell c = known.cell(growth_[head]);
    for (const Cell d : kNeighbourOffsets) {
      const Cell n = c + d;
      if (isFrontierCell(known, n) && clustered_(n) != stamp_) add(n);
    }
  }
  double best = std::numeric_limits<double>::infinity();
  double sx = 0;
  double sy = 0;
  for (const Cell c : cluster.cells) {
    const double dx = c.x - agent.x;
    const double dy = c.y - agent.y;
    const double distance = std::sqrt(dx * dx + dy * dy);
    if (distance < best) {
      best = distance;
      cluster.nearest = c;
    }
    sx += c.x;
    sy += c.y;
    for (const Cell o : kCardinalOffsets) {
      const Cell n = c + o;
      if (reached(n) && approached_(n) != own) {
        approached_(n) = own;
        cluster.approach.push_back(n);
      }
    }
  }
  const auto size = static_cast<double>(cluster.cells.size());
  cluster.min_distance = best;
  cluster.centroid_x = sx / size;
  cluster.centroid_y = sy / size;
}

}  // namespace scout
