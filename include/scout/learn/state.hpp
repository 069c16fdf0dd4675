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
#include <span>

#include "scout/heuristic/candidate.hpp"
#include "scout/world/belief.hpp"

namespace scout::learn {

inline constexpr int kStateSide = 50;     ///< side of a resized window [pixels]
inline constexpr int kStateChannels = 2;  ///< temp_mask, occupied
inline constexpr std::size_t kStateValues =
    static_cast<std::size_t>(kStateChannels) * kStateSide * kStateSide;
inline constexpr std::size_t kPackedStateBytes = kStateValues / 8;
static_assert(kStateValues % 8 == 0);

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

/// numpy.packbits of kStateValues 0/1 values into kPackedStateBytes bytes.
void packState(std::span<const std::uint8_t> state, std::span<std::uint8_t> packed);
/// numpy.unpackbits of one packed state into kStateValues floats.
void unpackState(std::span<const std::uint8_t> packed, std::span<float> state);

}  // namespace scout::learn
