#include "scout/learn/pooled_state.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "scout/core/error.hpp"
#include "scout/core/random.hpp"
#include "scout/grid/random_rectangles.hpp"

namespace scout::learn {
namespace {

constexpr std::size_t kPlane = static_cast<std::size_t>(kStateSide) * kStateSide;

TEST(PooledState, PoolIsTheMeanOfEachBlock) {
  std::vector<float> s(kStateValues, 0.0F);
  for (int y = 0; y < 5; ++y) s[static_cast<std::size_t>(y * kStateSide)] = 1;  // block (0, 0): 5
  s[kPlane + 49 * kStateSide + 49] = 1;  // channel 1, last block: 1
  std::vector<float> pooled(kPooledValues);
  poolState(s, pooled);
  EXPECT_EQ(pooled[0], 5.0F / 25.0F);
  EXPECT_EQ(pooled[kPooledValues - 1], 1.0F / 25.0F);
  for (std::size_t i = 1; i + 1 < kPooledValues; ++i) ASSERT_EQ(pooled[i], 0.0F) << i;
}

// The fast pooled cut equals cutting the 50 x 50 state and pooling it, bit
// for bit: for window sizes that divide 50 evenly and ones that do not, near
// the grid's edges and in its middle, with newly explored cells stamped in
// (some of them twice), on a non-square grid, while the belief grows (the
// cutter follows its explored log) and after switching to another belief.
TEST(PooledState, PooledStateCutterEqualsCutThenPool) {
  RandomRectanglesParams g;
  g.width = 53;
  g.height = 41;
  const OccupancyGrid truth = generateRandomRectangles(g, 9);
  Rng rng(4);
  std::vector<float> state(kStateValues);
  std::vector<float> reference(kPooledValues);
  for (const int d : {2, 7, 16, 20, 33, 40, 50, 64, 97, 150}) {
    PooledStateCutter cutter(d);
    for (int belief_round = 0; belief_round < 2; ++belief_round) {
      Belief belief(truth.width(), truth.height());
      for (int round = 0; round < 4; ++round) {
        for (int k = 0; k < 4; ++k) {
          const Cell at{static_cast<int>(rng.index(53)), static_cast<int>(rng.index(41))};
          if (truth.at(at) == CellState::Free) belief.scan(truth, at, Footprint(SensorModel{}));
        }
        std::vector<Candidate> candidates(6);
        for (Candidate& c : candidates) {
          c.point = {static_cast<int>(rng.index(53)), static_cast<int>(rng.index(41))};
          for (int j = 0; j < 30; ++j) {
            c.newly_explored.push_back(static_cast<std::uint32_t>(rng.index(53 * 41)));
          }
          c.newly_explored.push_back(c.newly_explored.front());
        }
        std::vector<float> fast(candidates.size() * kPooledValues);
        cutter.cut(belief, candidates, fast);
        for (std::size_t k = 0; k < candidates.size(); ++k) {
          extractState(belief, candidates[k], d, state);
          poolState(state, reference);
          for (std::size_t i = 0; i < kPooledValues; ++i) {
            ASSERT_EQ(fast[k * kPooledValues + i], reference[i])
                << "d " << d << " point " << candidates[k].point.x << "," << candidates[k].point.y
                << " value " << i;
          }
        }
      }
    }
  }
}

TEST(PooledState, RejectsBadSizesAndPoints) {
  Belief belief(4, 4);
  Candidate c;
  std::vector<float> pooled(kPooledValues - 1);
  EXPECT_THROW(extractPooledState(belief, c, 10, pooled), ParameterError);
  PooledStateCutter cutter(10);
  EXPECT_THROW(cutter.cut(belief, std::span<const Candidate>(&c, 1), pooled), ParameterError);
  EXPECT_THROW(PooledStateCutter(1), ParameterError);
  std::vector<float> one(kPooledValues);
  c.point = {4, 0};  // outside the 4 x 4 grid
  EXPECT_THROW(cutter.cut(belief, std::span<const Candidate>(&c, 1), one), ParameterError);
}

}  // namespace
}  // namespace scout::learn
