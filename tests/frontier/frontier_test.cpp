#include "scout/frontier/frontier.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "scout/core/error.hpp"
#include "scout/core/random.hpp"
#include "scout/frontier/sampling.hpp"
#include "scout/grid/random_rectangles.hpp"
#include "scout/world/belief.hpp"

namespace scout {
namespace {

TEST(SobelFrontier, FindsTheExploredSideOfTheEdge) {
  // Explore the left 3 columns of a 6 x 3 map.
  const OccupancyGrid truth(6, 3, CellState::Free);
  Belief belief(6, 3);
  belief.scan(truth, Cell{1, 1}, Footprint(SensorModel{SensorShape::Square, 1, false}));
  std::vector<Cell> f;
  sobelFrontier(belief.mask(), belief.map(), Cell{1, 1}, f);
  // Column 2 borders the unexplored column 3; columns 0 and 1 do not (padding
  // outside counts as explored), and the agent's own cell is excluded.
  ASSERT_EQ(f.size(), 3u);
  for (Cell c : f) EXPECT_EQ(c.x, 2);
}

TEST(SobelFrontier, ExcludesOccupiedAndUnexploredCells) {
  const OccupancyGrid truth = [] {
    OccupancyGrid t(5, 3, CellState::Free);
    t(Cell{2, 0}) = CellState::Occupied;
    return t;
  }();
  Belief belief(5, 3);
  belief.scan(truth, Cell{1, 1}, Footprint(SensorModel{SensorShape::Square, 1, false}));
  std::vector<Cell> f;
  sobelFrontier(belief.mask(), belief.map(), Cell{0, 0}, f);
  for (Cell c : f) {
    EXPECT_TRUE(belief.explored(c));
    EXPECT_EQ(belief.map()(c), CellState::Free);
  }
  EXPECT_EQ(f.size(), 2u);  // (2,1), (2,2); (2,0) is occupied
}

TEST(PlainFrontier, ExploredFreeCellsNextToUnexplored) {
  const OccupancyGrid truth(5, 5, CellState::Free);
  Belief belief(5, 5);
  belief.scan(truth, Cell{2, 2}, Footprint(SensorModel{SensorShape::Square, 1, false}));
  std::vector<Cell> f;
  plainFrontier(belief.mask(), belief.map(), Cell{2, 2}, f);
  EXPECT_EQ(f.size(), 8u);  // the ring around the agent
}

TEST(SobelFrontier, PropertyOnRandomBeliefs) {
  // Every Sobel frontier cell is explored, free, not the agent, and next to an
  // unexplored cell within its 3 x 3 window (a non-zero gradient needs one).
  RandomRectanglesParams p;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const OccupancyGrid truth = generateRandomRectangles(p, seed);
    Belief belief(truth.width(), truth.height());
    Rng rng(seed);
    const Footprint fp(SensorModel{});
    for (int i = 0; i < 15; ++i) {
      const Cell c{static_cast<int>(rng.uniformInt(0, 49)),
                   static_cast<int>(rng.uniformInt(0, 49))};
      belief.scan(truth, c, fp);
    }
    std::vector<Cell> f;
    const Cell agent{10, 10};
    sobelFrontier(belief.mask(), belief.map(), agent, f);
    for (Cell c : f) {
      ASSERT_TRUE(belief.explored(c));
      ASSERT_EQ(belief.map()(c), CellState::Free);
      ASSERT_FALSE(c == agent);
      bool open = false;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const Cell n{c.x + dx, c.y + dy};
          open |= truth.contains(n) && !belief.explored(n);
        }
      ASSERT_TRUE(open);
    }
  }
}

TEST(Sampling, TakesAllInDistanceOrderWhenFew) {
  std::vector<Cell> f{{5, 5}, {1, 0}, {0, 1}, {3, 3}};
  Rng rng(1);
  const auto s = sampleFrontier(f, Cell{0, 0}, SamplingParams{15, 12}, rng);
  ASSERT_EQ(s.size(), 4u);
  EXPECT_EQ(s[0], (Cell{1, 0}));  // tie with (0,1): row-major order first
  EXPECT_EQ(s[1], (Cell{0, 1}));
  EXPECT_EQ(s[2], (Cell{3, 3}));
  EXPECT_EQ(s[3], (Cell{5, 5}));
}

TEST(Sampling, NearestKThenRandomDistinctRest) {
  std::vector<Cell> f;
  for (int x = 1; x <= 40; ++x) f.push_back({x, 0});
  Rng rng(9);
  const auto s = sampleFrontier(f, Cell{0, 0}, SamplingParams{15, 12}, rng);
  ASSERT_EQ(s.size(), 15u);
  for (int i = 0; i < 12; ++i) EXPECT_EQ(s[static_cast<std::size_t>(i)], (Cell{i + 1, 0}));
  for (std::size_t i = 12; i < 15; ++i) {
    EXPECT_GT(s[i].x, 12);
    for (std::size_t j = 0; j < i; ++j) EXPECT_FALSE(s[i] == s[j]);
  }
  std::vector<Cell> g;
  for (int x = 40; x >= 1; --x) g.push_back({x, 0});
  Rng same(9);
  EXPECT_EQ(sampleFrontier(g, Cell{0, 0}, SamplingParams{15, 12}, same), s)
      << "the draw must not depend on the order the frontier was listed in";
}

// The selection without a sort against the reference's sort and shuffle:
// the same points in the same order and the same draws from the RNG, for
// frontiers below, at and far above N, any k (also 0 and N), in any order,
// with equal distances everywhere (a ring around the agent).
TEST(Sampling, SelectionEqualsTheSortAndShuffle) {
  Rng make(4);
  int cases = 0;
  for (int size : {1, 5, 15, 16, 17, 40, 300, 5000}) {
    for (const SamplingParams params :
         {SamplingParams{15, 12}, SamplingParams{15, 0}, SamplingParams{15, 15},
          SamplingParams{1, 0}, SamplingParams{1, 1}, SamplingParams{40, 7}}) {
      for (int layout = 0; layout < 3; ++layout) {
        std::vector<Cell> frontier;
        std::vector<char> used(400 * 400, 0);
        while (static_cast<int>(frontier.size()) < size) {
          Cell c{static_cast<int>(make.index(400)), static_cast<int>(make.index(400))};
          if (layout == 2) {  // a ring: many equal distances, ties by position
            const int r = 3 + static_cast<int>(make.index(3));
            const int a = static_cast<int>(make.index(static_cast<std::size_t>(8 * r)));
            c = a < 2 * r   ? Cell{200 - r + a, 200 - r}
                : a < 4 * r ? Cell{200 + r, 200 - r + (a - 2 * r)}
                : a < 6 * r ? Cell{200 + r - (a - 4 * r), 200 + r}
                            : Cell{200 - r, 200 + r - (a - 6 * r)};
            if (static_cast<int>(frontier.size()) >= 8 * 5 + 8 * 4 + 8 * 3) break;
          }
          auto& u = used[static_cast<std::size_t>(c.y) * 400 + static_cast<std::size_t>(c.x)];
          if (u) continue;
          u = 1;
          frontier.push_back(c);
        }
        if (layout == 1)
          std::sort(frontier.begin(), frontier.end(),
                    [](Cell a, Cell b) { return a.y != b.y ? a.y < b.y : a.x < b.x; });
        const Cell agent{200, 200};
        for (const std::uint64_t seed : {1u, 2u, 3u}) {
          Rng reference_rng(seed), fast_rng(seed);
          std::vector<Cell> reordered = frontier;
          std::vector<Cell> expected, got;
          sampleFrontier(reordered, agent, params, reference_rng, expected);
          selectFrontierSample(frontier, agent, params, fast_rng, got);
          ASSERT_EQ(got, expected) << size << " cells, N " << params.n << ", k " << params.k
                                   << ", layout " << layout << ", seed " << seed;
          ASSERT_EQ(fast_rng.bits(), reference_rng.bits()) << "the same draws";
          ++cases;
        }
      }
    }
  }
  EXPECT_EQ(cases, 8 * 6 * 3 * 3);
}

TEST(Sampling, ValidatesNAndK) {
  EXPECT_THROW((SamplingParams{5, 6}.validate()), ParameterError);
  EXPECT_THROW((SamplingParams{0, 0}.validate()), ParameterError);
  EXPECT_NO_THROW((SamplingParams{15, 0}.validate()));
}

}  // namespace
}  // namespace scout

#include "scout/frontier/frontier_tracker.hpp"

namespace scout {
namespace {

TEST(FrontierTracker, EqualsAFullSobelScanThroughoutExploration) {
  RandomRectanglesParams p;
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    const OccupancyGrid truth = generateRandomRectangles(p, seed);
    Belief belief(truth.width(), truth.height());
    const Footprint fp(SensorModel{SensorShape::Square, static_cast<int>(1 + seed % 3), false});
    FrontierTracker tracker;
    Rng rng(seed);
    Cell agent{0, 0};
    for (int i = 0; i < 60; ++i) {
      agent = {static_cast<int>(rng.uniformInt(0, 49)), static_cast<int>(rng.uniformInt(0, 49))};
      belief.scan(truth, agent, fp);
      if (i % 3 != 0) continue;  // several scans between updates, as in an episode
      tracker.update(belief);
      std::vector<Cell> incremental;
      tracker.collect(agent, incremental);
      std::vector<Cell> full;
      sobelFrontier(belief.mask(), belief.map(), agent, full);
      const auto rowMajor = [](Cell a, Cell b) { return a.y != b.y ? a.y < b.y : a.x < b.x; };
      std::sort(incremental.begin(), incremental.end(), rowMajor);
      ASSERT_EQ(incremental, full) << "seed " << seed << " scan " << i;
    }
    // A copy is another belief: the tracker rebuilds rather than mixing histories.
    Belief copy = belief;
    copy.scan(truth, Cell{25, 25}, fp);
    tracker.update(copy);
    std::vector<Cell> a;
    std::vector<Cell> b;
    tracker.collect(agent, a);
    sobelFrontier(copy.mask(), copy.map(), agent, b);
    EXPECT_EQ(a.size(), b.size());
  }
}

}  // namespace
}  // namespace scout
