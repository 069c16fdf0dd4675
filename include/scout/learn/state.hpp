#pragma once
/// The network's input for one candidate (SPEC "Learned H3"): a d x d window
/// centred on the frontier point, cut from temp_mask and from the agent's map,
/// each resized to 50 x 50 and stacked as [2, 50, 50].
///
/// Layout, identical when recording a dataset and at inference time:
///   channel 0 = temp_mask (1 = explored), channel 1 = the agent's map
///   (1 = known occupied, 0 = free or unknown); outside the grid reads as
///   explored and occupied (1 in both channels).
///   Window: cells point + (u - d/2, v - d/2) for u, v in [0, d) (integer
///   division, so for even d the point sits at index d/2).
///   Resize: nearest neighbour on pixel centres, output pixel i reads window
///   index floor((i + 0.5) d / 50) = ((2i + 1) d) / 100. It keeps the image
///   binary, so a stored state is exactly what the network saw, and it is the
///   same integer rule in C++ and in Python.
///   Storage order: channel, row (y), column (x); bit-packed states use
///   numpy.packbits order (most significant bit first) over those 5000 values.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "scout/heuristic/candidate.hpp"
#include "scout/world/belief.hpp"

namespace scout::learn {

inline constexpr int kStateSide = 50;     ///< side of a resized window [pixels]
inline constexpr int kStateChannels = 2;  ///< temp_mask, occupied
inline constexpr std::size_t kStateValues =
    static_cast<std::size_t>(kStateChannels) * kStateSide * kStateSide;
inline constexpr std::size_t kPackedStateBytes = kStateValues / 8;
static_assert(kStateValues % 8 == 0);

/// The pooled network's input (model.hpp, kPooledCnn): each channel's 5 x 5
/// blocks averaged, [2, 10, 10], in the same channel, row, column order.
inline constexpr int kPoolFactor = 5;
inline constexpr int kPooledSide = kStateSide / kPoolFactor;
inline constexpr std::size_t kPooledValues =
    static_cast<std::size_t>(kStateChannels) * kPooledSide * kPooledSide;
static_assert(kPooledSide * kPoolFactor == kStateSide);

/// Smallest and largest state size d [cells].
inline constexpr int kMinStateSize = 2;
inline constexpr int kMaxStateSize = 512;

/// Throws ParameterError unless kMinStateSize <= d <= kMaxStateSize.
void validateStateSize(int d);

/// Window index that output pixel `i` (0 .. 49) reads for a window of side d.
constexpr int resizeSource(int i, int d) noexcept { return ((2 * i + 1) * d) / (2 * kStateSide); }

/// The resize rule as it is written in cards and documentation.
inline constexpr const char* kResizeMethod =
    "nearest neighbour on pixel centres: out[i] = window[((2 i + 1) d) / 100]";

/// Cuts the state of `candidate` (temp_mask = belief mask + its newly_explored
/// cells) into `out`, kStateValues values of 0 or 1. Throws ParameterError for
/// a bad d or a wrong output size.
void extractState(const Belief& belief, const Candidate& candidate, int d,
                  std::span<std::uint8_t> out);
/// As above, as floats (0.0 or 1.0): the network's input.
void extractState(const Belief& belief, const Candidate& candidate, int d, std::span<float> out);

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

/// numpy.packbits of kStateValues 0/1 values into kPackedStateBytes bytes.
void packState(std::span<const std::uint8_t> state, std::span<std::uint8_t> packed);
/// numpy.unpackbits of one packed state into kStateValues floats.
void unpackState(std::span<const std::uint8_t> packed, std::span<float> state);

}  // namespace scout::learn
