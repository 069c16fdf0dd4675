#include "scout/learn/state.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include "scout/core/error.hpp"

namespace scout::learn {

void validateStateSize(int d) { requireInRange("d (state size)", d, kMinStateSize, kMaxStateSize); }

namespace {

// The d x d window of the two channels (temp_mask needs the candidate's newly
// explored cells stamped in), row-major, 1 outside the grid. Only the rows and
// columns the resize reads matter, but d <= 512 keeps the whole window small
// enough that building it is simpler than being clever.
struct Window {
  std::vector<std::uint8_t> temp;
  std::vector<std::uint8_t> occupied;
};

const Window& cutWindow(const Belief& belief, const Candidate& candidate, int d) {
  validateStateSize(d);
  const Mask& mask = belief.mask();
  const Grid<CellState>& known = belief.map();
  const int w = mask.width();
  const int h = mask.height();
  const int x0 = candidate.point.x - d / 2;
  const int y0 = candidate.point.y - d / 2;
  const auto side = static_cast<std::size_t>(d);
  thread_local Window window;
  window.temp.assign(side * side, 1);
  window.occupied.assign(side * side, 1);
  const int u_begin = std::max(0, -x0);
  const int u_end = std::min(d, w - x0);
  for (int v = std::max(0, -y0); v < std::min(d, h - y0); ++v) {
    const std::size_t row = static_cast<std::size_t>(y0 + v) * static_cast<std::size_t>(w);
    for (int u = u_begin; u < u_end; ++u) {
      const std::size_t i = row + static_cast<std::size_t>(x0 + u);
      const std::size_t j = static_cast<std::size_t>(v) * side + static_cast<std::size_t>(u);
      window.temp[j] = mask[i];
      window.occupied[j] = known[i] == CellState::Occupied;
    }
  }
  for (const std::uint32_t i : candidate.newly_explored) {
    const int x = static_cast<int>(i % static_cast<std::uint32_t>(w)) - x0;
    const int y = static_cast<int>(i / static_cast<std::uint32_t>(w)) - y0;
    if (x >= 0 && y >= 0 && x < d && y < d) {
      window.temp[static_cast<std::size_t>(y) * side + static_cast<std::size_t>(x)] = 1;
    }
  }
  return window;
}

// Writes the two resized channels through `put(index, value)`.
template <typename Put>
void cutState(const Belief& belief, const Candidate& candidate, int d, const Put& put) {
  const Window& window = cutWindow(belief, candidate, d);
  const auto side = static_cast<std::size_t>(d);
  constexpr std::size_t plane = static_cast<std::size_t>(kStateSide) * kStateSide;
  for (int oy = 0; oy < kStateSide; ++oy) {
    const std::size_t row = static_cast<std::size_t>(resizeSource(oy, d)) * side;
    for (int ox = 0; ox < kStateSide; ++ox) {
      const std::size_t j = row + static_cast<std::size_t>(resizeSource(ox, d));
      const std::size_t o =
          static_cast<std::size_t>(oy) * kStateSide + static_cast<std::size_t>(ox);
      put(o, window.temp[j]);
      put(plane + o, window.occupied[j]);
    }
  }
}

}  // namespace

void extractState(const Belief& belief, const Candidate& candidate, int d,
                  std::span<std::uint8_t> out) {
  requireSize("state buffer", out.size(), kStateValues);
  cutState(belief, candidate, d, [out](std::size_t i, std::uint8_t v) { out[i] = v; });
}

void extractState(const Belief& belief, const Candidate& candidate, int d, std::span<float> out) {
  requireSize("state buffer", out.size(), kStateValues);
  cutState(belief, candidate, d,
           [out](std::size_t i, std::uint8_t v) { out[i] = static_cast<float>(v); });
}

void packState(std::span<const std::uint8_t> state, std::span<std::uint8_t> packed) {
  requireSize("state", state.size(), kStateValues);
  requireSize("packed state", packed.size(), kPackedStateBytes);
  for (std::size_t b = 0; b < kPackedStateBytes; ++b) {
    std::uint8_t byte = 0;
    for (std::size_t k = 0; k < 8; ++k) {
      byte = static_cast<std::uint8_t>(byte | ((state[8 * b + k] != 0) << (7 - k)));
    }
    packed[b] = byte;
  }
}

void unpackState(std::span<const std::uint8_t> packed, std::span<float> state) {
  requireSize("packed state", packed.size(), kPackedStateBytes);
  requireSize("state", state.size(), kStateValues);
  for (std::size_t b = 0; b < kPackedStateBytes; ++b) {
    for (std::size_t k = 0; k < 8; ++k) {
      state[8 * b + k] = static_cast<float>((packed[b] >> (7 - k)) & 1U);
    }
  }
}

}  // namespace scout::learn
