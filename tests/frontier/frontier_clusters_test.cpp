// explore_lite's frontier clusters (frontier_clusters.hpp) on hand-drawn
// beliefs with hand-computed answers, and their invariants on random beliefs.
#include "scout/frontier/frontier_clusters.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "scout/core/random.hpp"
#include "scout/grid/motion.hpp"
#include "scout/grid/random_rectangles.hpp"
#include "support/ascii_belief.hpp"

namespace scout {
namespace {

using testing::asciiBelief;
using testing::findMark;

// The room of support/ascii_belief.hpp (kFrontierRoom).
const std::initializer_list<std::string>& kRoom = testing::kFrontierRoom;

const FrontierCluster* clusterWith(const std::vector<FrontierCluster>& clusters, Cell c) {
  for (const FrontierCluster& k : clusters) {
    if (std::find(k.cells.begin(), k.cells.end(), c) != k.cells.end()) return &k;
  }
  return nullptr;
}

std::vector<Cell> sorted(std::vector<Cell> cells) {
  std::sort(cells.begin(), cells.end(),
            [](Cell a, Cell b) { return a.y != b.y ? a.y < b.y : a.x < b.x; });
  return cells;
}

std::vector<Cell> row(int y, int x0, int x1) {
  std::vector<Cell> out;
  for (int x = x0; x <= x1; ++x) out.push_back({x, y});
  return out;
}

std::vector<Cell> column(int x, int y0, int y1) {
  std::vector<Cell> out;
  for (int y = y0; y <= y1; ++y) out.push_back({x, y});
  return out;
}

TEST(FrontierClusters, TheRoomByHand) {
  const Belief belief = asciiBelief(kRoom);
  const Cell agent = findMark(kRoom, 'A');
  ASSERT_EQ(agent, (Cell{2, 8}));
  FrontierClusterSearch search;
  std::vector<FrontierCluster> clusters;
  search.run(belief.map(), agent, clusters);
  ASSERT_EQ(clusters.size(), 3u);

  // The left edge is met first: the flood reaches (1, 8) in one step.
  const FrontierCluster& left = clusters[0];
  EXPECT_EQ(sorted(left.cells), column(0, 3, 12));
  EXPECT_EQ(left.cells.front(), (Cell{0, 8}));  // where the flood met it
  EXPECT_EQ(left.nearest, (Cell{0, 8}));
  EXPECT_DOUBLE_EQ(left.min_distance, 2.0);
  EXPECT_DOUBLE_EQ(left.centroid_x, 0.0);
  EXPECT_DOUBLE_EQ(left.centroid_y, 7.5);  // (3 + 12) / 2
  EXPECT_EQ(sorted(left.approach), column(1, 3, 12));

  const FrontierCluster* top = clusterWith(clusters, Cell{1, 0});
  ASSERT_NE(top, nullptr);
  EXPECT_EQ(sorted(top->cells), row(0, 1, 11));
  EXPECT_EQ(top->size(), 11u);
  EXPECT_EQ(top->nearest, (Cell{2, 0}));
  EXPECT_DOUBLE_EQ(top->min_distance, 8.0);
  EXPECT_DOUBLE_EQ(top->centroid_x, 6.0);  // (1 + 11) / 2
  EXPECT_DOUBLE_EQ(top->centroid_y, 0.0);
  EXPECT_EQ(sorted(top->approach), row(1, 1, 11));

  const FrontierCluster* gap = clusterWith(clusters, Cell{5, 13});
  ASSERT_NE(gap, nullptr);
  EXPECT_EQ(sorted(gap->cells), row(13, 5, 6));
  EXPECT_EQ(gap->nearest, (Cell{5, 13}));
  EXPECT_DOUBLE_EQ(gap->min_distance, std::sqrt(34.0));  // dx 3, dy 5
  EXPECT_DOUBLE_EQ(gap->centroid_x, 5.5);
  EXPECT_DOUBLE_EQ(gap->centroid_y, 13.0);
  EXPECT_EQ(sorted(gap->approach), row(12, 5, 6));

  // The corners (0, 0) and (13, 0) are not frontier cells: '#'; the room's
  // cells are reached, the unknown ones are not.
  EXPECT_TRUE(search.reached(Cell{12, 12}));
  EXPECT_FALSE(search.reached(Cell{0, 8}));
  EXPECT_FALSE(search.reached(Cell{13, 5}));
}

TEST(FrontierClusters, GrowEightConnectedFromUnknownCellsWithAFreeFourNeighbour) {
  // (1, 0) and (2, 1) touch only diagonally: one cluster, as explore_lite's
  // buildNewFrontier grows 8-connected. (4, 0) is unknown but its
  // 4-neighbours are walls: no frontier cell, although (3, 1) is free.
  const std::initializer_list<std::string> rows = {
      "#?##?",  //
      "#.?.#",  //
      "#A..#",  //
      "#####",  //
  };
  const Belief belief = asciiBelief(rows);
  FrontierClusterSearch search;
  std::vector<FrontierCluster> clusters;
  search.run(belief.map(), findMark(rows, 'A'), clusters);
  ASSERT_EQ(clusters.size(), 1u);
  const FrontierCluster& k = clusters[0];
  // The flood meets (1, 0) from (1, 1), the growth then adds (2, 1).
  EXPECT_EQ(k.cells, (std::vector<Cell>{{1, 0}, {2, 1}}));
  EXPECT_EQ(k.nearest, (Cell{2, 1}));
  EXPECT_DOUBLE_EQ(k.min_distance, std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(k.centroid_x, 1.5);
  EXPECT_DOUBLE_EQ(k.centroid_y, 0.5);
  // (1, 1) below (1, 0); then around (2, 1): up is a wall, left (1, 1) again,
  // right (3, 1), down (2, 2).
  EXPECT_EQ(k.approach, (std::vector<Cell>{{1, 1}, {3, 1}, {2, 2}}));
}

TEST(FrontierClusters, OnlyWhereTheAgentsFreeSpaceTouches) {
  // (7, 1) is a frontier cell of the right-hand room, which the wall at x = 3
  // cuts off from the agent: explore_lite's flood never meets it.
  const std::initializer_list<std::string> rows = {
      "#########",  //
      "#A.#...?#",  //
      "#..#...##",  //
      "#########",  //
  };
  const Belief belief = asciiBelief(rows);
  FrontierClusterSearch search;
  std::vector<FrontierCluster> clusters;
  search.run(belief.map(), findMark(rows, 'A'), clusters);
  EXPECT_TRUE(clusters.empty());
  EXPECT_FALSE(search.reached(Cell{5, 1}));
  // From inside the right-hand room it is found.
  search.run(belief.map(), Cell{5, 1}, clusters);
  ASSERT_EQ(clusters.size(), 1u);
  EXPECT_EQ(clusters[0].cells, (std::vector<Cell>{{7, 1}}));
  EXPECT_EQ(clusters[0].approach, (std::vector<Cell>{{6, 1}}));
  // An agent on an occupied cell finds nothing.
  search.run(belief.map(), Cell{0, 0}, clusters);
  EXPECT_TRUE(clusters.empty());
}

TEST(FrontierClusters, PropertyOnRandomBeliefs) {
  // Clusters are the 8-connected components of the frontier cells (unknown,
  // a free 4-neighbour) that touch the reached free space; approach cells are
  // reached free cells next to their cluster.
  RandomRectanglesParams p;
  p.width = p.height = 40;
  FrontierClusterSearch search;
  std::vector<FrontierCluster> clusters;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const OccupancyGrid truth = generateRandomRectangles(p, seed);
    Rng rng(seed);
    Belief belief(truth.width(), truth.height());
    const Footprint footprint(SensorModel{SensorShape::Square, 3, false});
    Cell agent{-1, -1};
    for (int scans = 0; scans < 6;) {
      const Cell c{static_cast<int>(rng.uniformInt(0, 39)),
                   static_cast<int>(rng.uniformInt(0, 39))};
      if (truth(c) != CellState::Free) continue;
      belief.scan(truth, c, footprint);
      agent = c;
      ++scans;
    }
    search.run(belief.map(), agent, clusters);
    const Grid<CellState>& known = belief.map();
    const auto isFree = [&](Cell c) { return known.contains(c) && known(c) == CellState::Free; };
    const auto isFrontier = [&](Cell c) {
      if (!known.contains(c) || known(c) != CellState::Unknown) return false;
      return std::any_of(kCardinalOffsets.begin(), kCardinalOffsets.end(),
                         [&](Cell d) { return isFree(c + d); });
    };
    Grid<int> owner(known.width(), known.height(), -1);
    for (std::size_t i = 0; i < clusters.size(); ++i) {
      ASSERT_FALSE(clusters[i].cells.empty());
      ASSERT_FALSE(clusters[i].approach.empty());
      for (const Cell c : clusters[i].cells) {
        ASSERT_TRUE(isFrontier(c)) << c;
        ASSERT_EQ(owner(c), -1) << "a cell in two clusters: " << c;
        owner(c) = static_cast<int>(i);
      }
      const std::set<std::pair<int, int>> cells = [&] {
        std::set<std::pair<int, int>> s;
        for (const Cell c : clusters[i].cells) s.insert({c.x, c.y});
        return s;
      }();
      for (const Cell a : clusters[i].approach) {
        ASSERT_TRUE(isFree(a) && search.reached(a)) << a;
        ASSERT_TRUE(std::any_of(kCardinalOffsets.begin(), kCardinalOffsets.end(), [&](Cell d) {
          return cells.count({(a + d).x, (a + d).y}) != 0;
        })) << a;
      }
    }
    for (int y = 0; y < known.height(); ++y) {
      for (int x = 0; x < known.width(); ++x) {
        const Cell c{x, y};
        if (!isFrontier(c)) continue;
        const bool touches =
            std::any_of(kCardinalOffsets.begin(), kCardinalOffsets.end(),
                        [&](Cell d) { return known.contains(c + d) && search.reached(c + d); });
        if (touches) {
          ASSERT_NE(owner(c), -1) << "a frontier cell the flood met is missing: " << c;
        }
        // Components: 8-neighbouring frontier cells share their cluster.
        for (const Cell d : kNeighbourOffsets) {
          const Cell n = c + d;
          if (owner(c) != -1 && isFrontier(n)) {
            ASSERT_EQ(owner(n), owner(c)) << c << " " << n;
          }
        }
      }
    }
  }
}

}  // namespace
}  // namespace scout
