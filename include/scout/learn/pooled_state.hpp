#pragma once
/// The pooled state: the input of the pooled network (model.hpp, kPooledCnn),
/// each channel of the [2, 50, 50] state (state.hpp) averaged over 5 x 5
/// blocks to [2, 10, 10], in the same channel, row, column order. Each value is
/// an exact count of ones divided by 25.
///
/// Two ways to get it: the plain one (extractState, then poolState), and
/// PooledStateCutter, the planner's fast path, equal to it bit for bit.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "scout/heuristic/candidate.hpp"
#include "scout/learn/state.hpp"
#include "scout/world/belief.hpp"

namespace scout::learn {

inline constexpr int kPoolFactor = 5;
inline constexpr int kPooledSide = kStateSide / kPoolFactor;
inline constexpr std::size_t kPooledValues =
    static_cast<std::size_t>(kStateChannels) * kPooledSide * kPooledSide;
static_assert(kPooledSide * kPoolFactor == kStateSide);

/// The plain pooling: out[c][y][x] = mean of state[c][5y .. 5y+4][5x .. 5x+4]
/// (kStateValues in, kPooledValues out), each mean a count of ones / 25.
void poolState(std::span<const float> state, std::span<float> pooled);

/// extractState followed by poolState: the plain pooled state (the reference
/// that PooledStateCutter is tested against).
void extractPooledState(const Belief& belief, const Candidate& candidate, int d,
                        std::span<float> out);

/// The pooled states of a decision's candidates, fast: the planner's path for
/// the pooled network. It keeps a copy of the belief's two channels, padded
/// by d / 2 + 1 cells of "outside" and packed one byte per cell, up to date
/// from the belief's explored log (rebuilt for another belief), and sums each
/// pooled block's weighted window cells straight from it, without the 50 x 50
/// image. Equal to extractPooledState to the last bit (both divide the same
/// exact count by 25), which a test checks. Not thread-safe: one per planner.
class PooledStateCutter {
 public:
  /// Throws ParameterError for a bad d.
  explicit PooledStateCutter(int d);
  ~PooledStateCutter();
  PooledStateCutter(const PooledStateCutter&) = delete;
  PooledStateCutter& operator=(const PooledStateCutter&) = delete;

  /// out: candidates.size() x kPooledValues floats. Every candidate's point
  /// must lie in the grid.
  void cut(const Belief& belief, std::span<const Candidate> candidates, std::span<float> out);

 private:
  struct Axis;
  void update(const Belief& belief);

  int d_;
  int span_;
  int margin_;
  std::unique_ptr<Axis> axis_;
  int width_ = -1;
  int height_ = -1;
  std::uint64_t identity_ = 0;
  std::size_t log_position_ = 0;
  std::vector<std::uint8_t> codes_;
  std::vector<std::uint8_t> column_sums_;
  std::vector<std::int16_t> wide_sums_;
  std::vector<std::uint32_t> stamped_;
};

}  // namespace scout::learn
