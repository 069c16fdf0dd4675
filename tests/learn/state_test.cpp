#include "scout/learn/state.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "scout/core/error.hpp"
#include "support/ascii_grid.hpp"

namespace scout::learn {
namespace {

constexpr std::size_t kPlane = static_cast<std::size_t>(kStateSide) * kStateSide;

TEST(State, ResizeRuleIsNearestOnPixelCentres) {
  // d = 50: identity. d = 25: every window cell twice. d = 100: every other one.
  for (int i = 0; i < kStateSide; ++i) {
    EXPECT_EQ(resizeSource(i, 50), i);
    EXPECT_EQ(resizeSource(i, 25), i / 2);
    EXPECT_EQ(resizeSource(i, 100), 2 * i + 1);
  }
  EXPECT_EQ(resizeSource(0, 40), 0);
  EXPECT_EQ(resizeSource(49, 40), 39);
}

TEST(State, ChannelsWindowAndOutOfGrid) {
  const OccupancyGrid truth = testing::asciiGrid({
      "......",
      ".#....",
      "......",
      "......",
  });
  Belief belief(truth.width(), truth.height());
  SensorModel sensor;
  sensor.radius = 1;
  belief.scan(truth, {1, 1}, Footprint(sensor));  // explores x, y in 0 .. 2
  Candidate c;
  c.point = {2, 2};
  c.newly_explored = {static_cast<std::uint32_t>(3 * 6 + 5)};  // (5, 3) in temp_mask only
  std::vector<std::uint8_t> s(kStateValues);
  extractState(belief, c, 50, s);  // d = 50: window cell (u, v) is point + (u - 25, v - 25)
  const auto at = [&](int channel, Cell cell) {
    const int u = cell.x - c.point.x + 25;
    const int v = cell.y - c.point.y + 25;
    return s[static_cast<std::size_t>(channel) * kPlane + static_cast<std::size_t>(v) * kStateSide +
             static_cast<std::size_t>(u)];
  };
  EXPECT_EQ(at(0, {0, 0}), 1);   // explored
  EXPECT_EQ(at(0, {3, 0}), 0);   // unexplored
  EXPECT_EQ(at(0, {5, 3}), 1);   // newly explored along the candidate's path
  EXPECT_EQ(at(1, {1, 1}), 1);   // known occupied
  EXPECT_EQ(at(1, {2, 1}), 0);   // known free
  EXPECT_EQ(at(1, {3, 1}), 0);   // unknown reads as not occupied
  EXPECT_EQ(at(0, {-1, 0}), 1);  // outside: explored ...
  EXPECT_EQ(at(1, {-1, 0}), 1);  // ... and occupied
  EXPECT_EQ(at(0, {6, 3}), 1);
  EXPECT_EQ(at(1, {2, 4}), 1);
  std::vector<float> f(kStateValues);
  extractState(belief, c, 50, f);
  for (std::size_t i = 0; i < kStateValues; ++i) ASSERT_EQ(f[i], static_cast<float>(s[i]));
}

TEST(State, SmallWindowIsUpsampled) {
  const OccupancyGrid truth(10, 10, CellState::Free);
  Belief belief(10, 10);
  belief.scan(truth, {5, 5}, Footprint(SensorModel{}));  // 7 x 7 around (5, 5)
  Candidate c;
  c.point = {5, 5};
  std::vector<std::uint8_t> s(kStateValues);
  extractState(belief, c, 10, s);  // window x, y in 0 .. 9; each cell 5 x 5 pixels
  for (int oy = 0; oy < kStateSide; ++oy) {
    for (int ox = 0; ox < kStateSide; ++ox) {
      const int x = ox / 5;
      const int y = oy / 5;
      const bool explored = x >= 2 && x <= 8 && y >= 2 && y <= 8;
      ASSERT_EQ(s[static_cast<std::size_t>(oy) * kStateSide + static_cast<std::size_t>(ox)],
                explored ? 1 : 0);
    }
  }
}

TEST(State, PackIsNumpyPackbits) {
  std::vector<std::uint8_t> s(kStateValues, 0);
  s[0] = 1;     // first byte's most significant bit
  s[9] = 1;     // second byte, bit 6
  s[4999] = 1;  // last byte's least significant bit
  std::vector<std::uint8_t> packed(kPackedStateBytes);
  packState(s, packed);
  EXPECT_EQ(packed[0], 0x80);
  EXPECT_EQ(packed[1], 0x40);
  EXPECT_EQ(packed[624], 0x01);
  std::vector<float> back(kStateValues);
  unpackState(packed, back);
  for (std::size_t i = 0; i < kStateValues; ++i) ASSERT_EQ(back[i], static_cast<float>(s[i]));
}

TEST(State, RejectsBadSizes) {
  Belief belief(4, 4);
  Candidate c;
  std::vector<std::uint8_t> s(kStateValues);
  EXPECT_THROW(extractState(belief, c, 1, s), ParameterError);
  std::vector<std::uint8_t> small(10);
  EXPECT_THROW(extractState(belief, c, 10, small), ParameterError);
}

}  // namespace
}  // namespace scout::learn
