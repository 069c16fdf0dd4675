#include "scout/learn/pooled_state.hpp"

#include <algorithm>
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "avx2_clones.hpp"
#include "scout/core/error.hpp"

namespace scout::learn {

namespace {

constexpr float kPoolArea = static_cast<float>(kPoolFactor * kPoolFactor);

}  // namespace

void poolState(std::span<const float> state, std::span<float> pooled) {
  requireSize("state", state.size(), kStateValues);
  requireSize("pooled state", pooled.size(), kPooledValues);
  for (int c = 0; c < kStateChannels; ++c) {
    for (int py = 0; py < kPooledSide; ++py) {
      for (int px = 0; px < kPooledSide; ++px) {
        float count = 0;
        for (int y = kPoolFactor * py; y < kPoolFactor * (py + 1); ++y) {
          for (int x = kPoolFactor * px; x < kPoolFactor * (px + 1); ++x) {
            count += state[static_cast<std::size_t>((c * kStateSide + y) * kStateSide + x)];
          }
        }
        pooled[static_cast<std::size_t>((c * kPooledSide + py) * kPooledSide + px)] =
            count / kPoolArea;
      }
    }
  }
}

void extractPooledState(const Belief& belief, const Candidate& candidate, int d,
                        std::span<float> out) {
  requireSize("pooled state", out.size(), kPooledValues);
  thread_local std::vector<float> state(kStateValues);
  extractState(belief, candidate, d, state);
  poolState(state, out);
}

namespace {

// How the resize and the 5 x 5 pool weigh the window along one axis: window
// index `index` is read by `count` output pixels of pooled block `block`.
// Output pixels read nondecreasing indices, so taps come sorted by index and
// by block; an index appears in up to two blocks (more only for d < 10).
struct AxisTaps {
  struct Tap {
    int index;
    int block;
    int count;
  };
  std::vector<Tap> taps;
  std::vector<int> first;  // [d + 1]: the taps of index u are first[u] .. first[u + 1] - 1
  std::array<int, kPooledSide + 1> block_first{};  // the taps of block b, likewise
};

AxisTaps makeAxisTaps(int d) {
  AxisTaps axis;
  for (int i = 0; i < kStateSide; ++i) {
    const int u = resizeSource(i, d);
    const int block = i / kPoolFactor;
    if (!axis.taps.empty() && axis.taps.back().index == u && axis.taps.back().block == block) {
      ++axis.taps.back().count;
    } else {
      axis.taps.push_back({u, block, 1});
    }
  }
  axis.first.assign(static_cast<std::size_t>(d) + 1, 0);
  for (const AxisTaps::Tap& t : axis.taps) {
    ++axis.first[static_cast<std::size_t>(t.index) + 1];
    ++axis.block_first[static_cast<std::size_t>(t.block) + 1];
  }
  for (std::size_t u = 1; u < axis.first.size(); ++u) axis.first[u] += axis.first[u - 1];
  for (std::size_t b = 1; b < axis.block_first.size(); ++b) {
    axis.block_first[b] += axis.block_first[b - 1];
  }
  return axis;
}

// A cell of the padded copy: temp_mask in the low nibble, occupied in the
// high one. Sums of up to 15 of them keep the nibbles apart.
constexpr std::uint8_t kOutsideCode = 0x11;
std::uint8_t cellCode(std::uint8_t explored, CellState known) {
  return static_cast<std::uint8_t>((explored != 0) | ((known == CellState::Occupied) << 4));
}

}  // namespace

struct PooledStateCutter::Axis : AxisTaps {
  // Dense [block][index] copy of the taps' counts, for the column pass.
  std::vector<std::int16_t> weights;
};

// The passes run over `span_` columns, d rounded up to whole 32-byte vectors
// (the extra columns have weight 0), so they need no scalar remainder loops;
// the padded copy has that many columns more on the right.
PooledStateCutter::PooledStateCutter(int d) : d_(d), span_((d + 31) / 32 * 32), margin_(d / 2 + 1) {
  validateStateSize(d);
  axis_ = std::make_unique<Axis>(Axis{makeAxisTaps(d), {}});
  axis_->weights.assign(static_cast<std::size_t>(kPooledSide) * static_cast<std::size_t>(span_), 0);
  for (const AxisTaps::Tap& t : axis_->taps) {
    axis_->weights[static_cast<std::size_t>(t.block * span_ + t.index)] =
        static_cast<std::int16_t>(t.count);
  }
}

PooledStateCutter::~PooledStateCutter() = default;

void PooledStateCutter::update(const Belief& belief) {
  const Mask& mask = belief.mask();
  const Grid<CellState>& known = belief.map();
  const auto& log = belief.exploredLog();
  const int w = mask.width();
  const int h = mask.height();
  const auto stride = static_cast<std::size_t>(w + 2 * margin_ + span_ - d_);
  const auto at = [&](std::size_t i) {
    const std::size_t x = i % static_cast<std::size_t>(w);
    const std::size_t y = i / static_cast<std::size_t>(w);
    return (y + static_cast<std::size_t>(margin_)) * stride + x + static_cast<std::size_t>(margin_);
  };
  if (belief.identity() != identity_ || log.size() < log_position_ || w != width_ || h != height_) {
    width_ = w;
    height_ = h;
    codes_.assign(stride * static_cast<std::size_t>(h + 2 * margin_), kOutsideCode);
    for (std::size_t i = 0; i < mask.size(); ++i) codes_[at(i)] = cellCode(mask[i], known[i]);
    identity_ = belief.identity();
    log_position_ = log.size();
    return;
  }
  for (; log_position_ < log.size(); ++log_position_) {
    const std::uint32_t i = log[log_position_];
    codes_[at(i)] = cellCode(mask[i], known[i]);
  }
}

// An AVX2 copy beside the baseline one, picked by the CPU at load time
// (integer sums: the same results either way).
SCOUT_AVX2_CLONES
void PooledStateCutter::cut(const Belief& belief, std::span<const Candidate> candidates,
                            std::span<float> out) {
  requireSize("pooled states", out.size(), candidates.size() * kPooledValues);
  update(belief);
  const Axis& axis = *axis_;
  const auto span = static_cast<std::size_t>(span_);
  const auto stride = static_cast<std::size_t>(width_ + 2 * margin_ + span_ - d_);
  const Mask& mask = belief.mask();
  column_sums_.resize(span);
  wide_sums_.resize(span);
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    const Candidate& c = candidates[k];
    if (!mask.contains(c.point)) {
      throw ParameterError(
          "candidate point", std::to_string(c.point.x) + "," + std::to_string(c.point.y),
          "a cell of the " + std::to_string(width_) + " x " + std::to_string(height_) + " grid");
    }
    // The window's top-left cell in the padded copy (the point is in the grid).
    const std::size_t x0 = static_cast<std::size_t>(c.point.x + margin_ - d_ / 2);
    const std::size_t y0 = static_cast<std::size_t>(c.point.y + margin_ - d_ / 2);
    std::array<int, kPooledSide * kPooledSide> temp{};
    std::array<int, kPooledSide * kPooledSide> occupied{};
    for (int by = 0; by < kPooledSide; ++by) {
      // Rows of the block row, weighed: every column's sum stays <= 5 per nibble.
      // (Plain restrict pointers: through a vector's operator[] the compiler
      // must assume a byte store may change the vector and cannot vectorize.)
      std::uint8_t* __restrict sums = column_sums_.data();
      std::fill(sums, sums + span, std::uint8_t{0});
      for (int t = axis.block_first[static_cast<std::size_t>(by)];
           t < axis.block_first[static_cast<std::size_t>(by) + 1]; ++t) {
        const AxisTaps::Tap& row = axis.taps[static_cast<std::size_t>(t)];
        const std::uint8_t* __restrict src =
            codes_.data() + (y0 + static_cast<std::size_t>(row.index)) * stride + x0;
        // Added `count` times rather than multiplied: vectors have no byte
        // multiply.
        for (int repeat = 0; repeat < row.count; ++repeat) {
          for (std::size_t u = 0; u < span; ++u) {
            sums[u] = static_cast<std::uint8_t>(sums[u] + src[u]);
          }
        }
      }
      // Then the columns of each block, as dense dot products over the
      // window's columns with the occupied nibble moved to the high byte:
      // each channel's block sum is <= 25, so neither byte overflows.
      // (16-bit signed lanes, the pattern vector multiply-add instructions take.)
      std::int16_t* __restrict wide = wide_sums_.data();
      for (std::size_t u = 0; u < span; ++u) {
        wide[u] = static_cast<std::int16_t>((sums[u] & 0x0F) | ((sums[u] & 0xF0) << 4));
      }
      for (int bx = 0; bx < kPooledSide; ++bx) {
        const std::int16_t* __restrict weight =
            axis.weights.data() + static_cast<std::size_t>(bx) * span;
        std::int32_t both = 0;
        for (std::size_t u = 0; u < span; ++u)
          both += static_cast<std::int32_t>(weight[u]) * wide[u];
        temp[static_cast<std::size_t>(by * kPooledSide + bx)] = static_cast<int>(both & 0xFF);
        occupied[static_cast<std::size_t>(by * kPooledSide + bx)] = static_cast<int>(both >> 8);
      }
    }
    // temp_mask = mask | the candidate's newly explored cells: add each one
    // inside the window that the mask has unexplored, once however often the
    // list names it.
    std::span<const std::uint32_t> stamped = c.newly_explored;
    // The evaluator lists them sorted and once each; anything else is made so.
    if (std::adjacent_find(stamped.begin(), stamped.end(), std::greater_equal<>()) !=
        stamped.end()) {
      stamped_.assign(stamped.begin(), stamped.end());
      std::sort(stamped_.begin(), stamped_.end());
      stamped_.erase(std::unique(stamped_.begin(), stamped_.end()), stamped_.end());
      stamped = stamped_;
    }
    const auto width = static_cast<std::uint32_t>(width_);
    for (const std::uint32_t i : stamped) {
      if (i >= mask.size() || mask[i] != 0) continue;
      const int u = static_cast<int>(i % width) + margin_ - static_cast<int>(x0);
      const int v = static_cast<int>(i / width) + margin_ - static_cast<int>(y0);
      if (u < 0 || v < 0 || u >= d_ || v >= d_) continue;
      for (int a = axis.first[static_cast<std::size_t>(v)];
           a < axis.first[static_cast<std::size_t>(v) + 1]; ++a) {
        for (int b = axis.first[static_cast<std::size_t>(u)];
             b < axis.first[static_cast<std::size_t>(u) + 1]; ++b) {
          const AxisTaps::Tap& row = axis.taps[static_cast<std::size_t>(a)];
          const AxisTaps::Tap& col = axis.taps[static_cast<std::size_t>(b)];
          temp[static_cast<std::size_t>(row.block * kPooledSide + col.block)] +=
              row.count * col.count;
        }
      }
    }
    float* dst = out.data() + k * kPooledValues;
    for (std::size_t i = 0; i < temp.size(); ++i) {
      dst[i] = static_cast<float>(temp[i]) / kPoolArea;
      dst[temp.size() + i] = static_cast<float>(occupied[i]) / kPoolArea;
    }
  }
}

}  // namespace scout::learn
