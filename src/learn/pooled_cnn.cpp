#include "pooled_cnn.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>

#include "avx2_clones.hpp"
#include "scout/core/error.hpp"

namespace scout::learn {

PooledCnn::PooledCnn(const Weights& w)
    : channels_(w.channels),
      hidden_(w.hidden),
      fc2_bias_(w.fc2_bias),
      label_mean_(w.label_mean),
      label_std_(w.label_std) {
  requireInRange("pooled CNN channels", channels_, 1, 256);
  requireInRange("pooled CNN hidden", hidden_, 1, 4096);
  const auto c = static_cast<std::size_t>(channels_);
  const auto h = static_cast<std::size_t>(hidden_);
  const std::size_t features = c * kPositions;
  requireSize("conv weight", w.conv_weight.size(), c * kTaps);
  requireSize("conv bias", w.conv_bias.size(), c);
  requireSize("fc1 weight", w.fc1_weight.size(), h * features);
  requireSize("fc1 bias", w.fc1_bias.size(), h);
  requireSize("fc2 weight", w.fc2_weight.size(), h);
  conv_weight_.resize(kTaps * c);
  for (std::size_t o = 0; o < c; ++o) {
    for (std::size_t t = 0; t < kTaps; ++t) conv_weight_[t * c + o] = w.conv_weight[o * kTaps + t];
  }
  conv_bias_ = w.conv_bias;
  fc1_weight_.resize(features * h);
  for (std::size_t j = 0; j < h; ++j) {
    for (std::size_t f = 0; f < features; ++f)
      fc1_weight_[f * h + j] = w.fc1_weight[j * features + f];
  }
  fc1_bias_ = w.fc1_bias;
  fc2_weight_ = w.fc2_weight;
  position_sums_.resize(kSide * c);
  conv_.resize(static_cast<std::size_t>(kPositions) * c);
  hidden_values_.resize(h);
}

namespace {

// One state through the network. C and H are the channel count and hidden
// width when known at compile time (the default layout's 8 and 32), 0 when
// not: with them fixed, the compiler keeps the accumulators in registers.
// Either way the sums run in the same order, so the results are identical.
template <std::size_t C, std::size_t H>
[[gnu::always_inline]] inline float forwardOne(
    const float* __restrict x, std::size_t c_runtime, std::size_t h_runtime,
    const float* __restrict conv_weight, const float* __restrict conv_bias,
    const float* __restrict fc1_weight, const float* __restrict fc1_bias,
    const float* __restrict fc2_weight, float fc2_bias, float* __restrict position_sums,
    float* __restrict conv, float* __restrict hidden) {
  constexpr int kIn = kPooledSide;
  constexpr int kSide = PooledCnn::kSide;
  constexpr std::size_t kPositions = PooledCnn::kPositions;
  constexpr std::size_t kTaps = PooledCnn::kTaps;
  const std::size_t c = C != 0 ? C : c_runtime;
  const std::size_t h = H != 0 ? H : h_runtime;
  // The 3 x 3 patch of every output position in the weights' tap order
  // (input channel, row, column), read through a table from a copy of the
  // input with a zero border (the padding).
  constexpr int kPadded = kIn + 2;
  std::array<float, kStateChannels * kPadded * kPadded> padded{};
  for (int ci = 0; ci < kStateChannels; ++ci) {
    for (int y = 0; y < kIn; ++y) {
      for (int xx = 0; xx < kIn; ++xx) {
        padded[static_cast<std::size_t>((ci * kPadded + y + 1) * kPadded + xx + 1)] =
            x[(ci * kIn + y) * kIn + xx];
      }
    }
  }
  static constexpr auto kPatchSource = [] {
    std::array<std::uint16_t, kPositions * kTaps> source{};
    std::size_t k = 0;
    for (int oy = 0; oy < kSide; ++oy) {
      for (int ox = 0; ox < kSide; ++ox) {
        for (int ci = 0; ci < kStateChannels; ++ci) {
          for (int ky = 0; ky < 3; ++ky) {
            for (int kx = 0; kx < 3; ++kx) {
              source[k++] =
                  static_cast<std::uint16_t>((ci * kPadded + 2 * oy + ky) * kPadded + 2 * ox + kx);
            }
          }
        }
      }
    }
    return source;
  }();
  // Convolution + ReLU: conv[p][o]. The five positions of an output row are
  // summed side by side, so that five independent chains of additions hide
  // each other's latency.
  const auto convolve = [&](float* __restrict acc) {
    for (int oy = 0; oy < kSide; ++oy) {
      const std::size_t row = static_cast<std::size_t>(oy) * kSide;
      for (std::size_t q = 0; q < kSide; ++q) {
        for (std::size_t o = 0; o < c; ++o) acc[q * c + o] = conv_bias[o];
      }
      for (std::size_t t = 0; t < kTaps; ++t) {
        const float* __restrict wt = conv_weight + t * c;
        for (std::size_t q = 0; q < kSide; ++q) {
          const float a = padded[kPatchSource[(row + q) * kTaps + t]];
          for (std::size_t o = 0; o < c; ++o) acc[q * c + o] += a * wt[o];
        }
      }
      for (std::size_t q = 0; q < kSide; ++q) {
        for (std::size_t o = 0; o < c; ++o)
          conv[(row + q) * c + o] = std::max(acc[q * c + o], 0.0F);
      }
    }
  };
  if constexpr (C != 0) {
    std::array<float, kSide * C> acc;  // locals the compiler can keep in registers
    convolve(acc.data());
  } else {
    convolve(position_sums);
  }
  // Fully connected + ReLU over torch's flatten order (channel, position).
  const auto fully_connected = [&](float* __restrict sums) {
    for (std::size_t j = 0; j < h; ++j) sums[j] = fc1_bias[j];
    for (std::size_t o = 0; o < c; ++o) {
      for (std::size_t p = 0; p < kPositions; ++p) {
        const float a = conv[p * c + o];
        const float* __restrict wt = fc1_weight + (o * kPositions + p) * h;
        for (std::size_t j = 0; j < h; ++j) sums[j] += a * wt[j];
      }
    }
    float y = fc2_bias;
    for (std::size_t j = 0; j < h; ++j) y += std::max(sums[j], 0.0F) * fc2_weight[j];
    return y;
  };
  if constexpr (H != 0) {
    std::array<float, H> sums;  // a local the compiler can keep in registers
    return fully_connected(sums.data());
  } else {
    return fully_connected(hidden);
  }
}

}  // namespace

// On x86-64 an AVX2 copy is compiled beside the baseline one and picked at
// load time by the CPU: wider vectors, the same operations in the same order
// (floating-point contraction stays off), so the same results.
SCOUT_AVX2_CLONES
void PooledCnn::forward(std::span<const float> pooled, std::span<double> out) {
  if (pooled.size() != out.size() * kPooledValues) {
    throw ParameterError(
        "pooled states size", std::to_string(pooled.size()),
        std::to_string(out.size()) + " x " + std::to_string(kPooledValues) + " floats");
  }
  const auto c = static_cast<std::size_t>(channels_);
  const auto h = static_cast<std::size_t>(hidden_);
  const bool fixed = c == kDefaultChannels && h == kDefaultHidden;
  for (std::size_t b = 0; b < out.size(); ++b) {
    const float* x = pooled.data() + b * kPooledValues;
    const float y = fixed ? forwardOne<kDefaultChannels, kDefaultHidden>(
                                x, c, h, conv_weight_.data(), conv_bias_.data(), fc1_weight_.data(),
                                fc1_bias_.data(), fc2_weight_.data(), fc2_bias_,
                                position_sums_.data(), conv_.data(), hidden_values_.data())
                          : forwardOne<0, 0>(x, c, h, conv_weight_.data(), conv_bias_.data(),
                                             fc1_weight_.data(), fc1_bias_.data(),
                                             fc2_weight_.data(), fc2_bias_, position_sums_.data(),
                                             conv_.data(), hidden_values_.data());
    out[b] = static_cast<double>(y * label_std_ + label_mean_);
  }
}

}  // namespace scout::learn
