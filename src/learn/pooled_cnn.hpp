#pragma once
// The pooled network (model.hpp, kPooledCnn) as plain loops over its weights,
// for the planner: a decision's batch of about 15 candidates is far too small
// for libtorch's per-operator overhead (Debian's libtorch 1.13 spends about
// 50 us on a convolution of [15, 2, 10, 10] alone). libtorch's forward stays
// the reference: a test checks that both give the same outputs.
// Private to scout_learn; no libtorch here.

#include <cstddef>
#include <span>
#include <vector>

#include "scout/learn/pooled_state.hpp"

namespace scout::learn {

class PooledCnn {
 public:
  /// Output side of the convolution: 10 -> 5 (3x3, stride 2, pad 1).
  static constexpr int kSide = kPooledSide / 2;
  static constexpr int kPositions = kSide * kSide;
  static constexpr int kTaps = kStateChannels * 3 * 3;
  /// The default layout's sizes, for which forward has a compiled-in path.
  static constexpr std::size_t kDefaultChannels = 8;
  static constexpr std::size_t kDefaultHidden = 32;

  /// Weights in libtorch's layouts: conv [c, 2, 3, 3] and [c], fc1 [hidden,
  /// c * 25] and [hidden], fc2 [1, hidden] and [1]; the output is
  /// raw * label_std + label_mean.
  struct Weights {
    int channels = 0;
    int hidden = 0;
    std::vector<float> conv_weight;
    std::vector<float> conv_bias;
    std::vector<float> fc1_weight;
    std::vector<float> fc1_bias;
    std::vector<float> fc2_weight;
    float fc2_bias = 0;
    float label_mean = 0;
    float label_std = 1;
  };

  /// Throws ParameterError when a weight array has the wrong size.
  explicit PooledCnn(const Weights& weights);

  /// pooled: out.size() pooled states of kPooledValues floats each.
  void forward(std::span<const float> pooled, std::span<double> out);

 private:
  int channels_;
  int hidden_;
  // Transposed so the innermost loops run over contiguous output channels.
  std::vector<float> conv_weight_;  // [kTaps][channels]
  std::vector<float> conv_bias_;    // [channels]
  std::vector<float> fc1_weight_;   // [channels * kPositions (torch's flatten order)][hidden]
  std::vector<float> fc1_bias_;     // [hidden]
  std::vector<float> fc2_weight_;   // [hidden]
  float fc2_bias_;
  float label_mean_;
  float label_std_;
  // Scratch for one state.
  std::vector<float> position_sums_;  // [kSide][channels]: one output row's sums
  std::vector<float> conv_;           // [kPositions][channels]
  std::vector<float> hidden_values_;
};

}  // namespace scout::learn
