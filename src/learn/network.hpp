#pragma once
// scout's H3 network as a libtorch module (private to scout_learn: the only
// header that includes libtorch, used by its two translation units).

#include <torch/torch.h>

#include "scout/learn/model.hpp"
#include "scout/learn/pooled_state.hpp"
#include "scout/learn/state.hpp"

namespace scout::learn {

// Both layouts of model.hpp; the card's architecture decides which one is
// built. A saved file of one layout does not load as the other: torch::load
// refuses the missing submodules, and the pooled forward pass refuses weights
// of another shape (a test checks both).
class NetImpl : public torch::nn::Module {
 public:
  explicit NetImpl(const NetworkArch& arch) : pooled_(arch.name == kPooledCnn) {
    arch.validate();
    const int last = arch.channels.back();
    if (pooled_) {
      conv1_ = torch::nn::Conv2d(
          torch::nn::Conv2dOptions(kStateChannels, arch.channels[0], 3).stride(2).padding(1));
    } else {
      conv1_ = torch::nn::Conv2d(
          torch::nn::Conv2dOptions(kStateChannels, arch.channels[0], 5).stride(2).padding(2));
      conv2_ = torch::nn::Conv2d(
          torch::nn::Conv2dOptions(arch.channels[0], arch.channels[1], 3).stride(2).padding(1));
      conv3_ = torch::nn::Conv2d(
          torch::nn::Conv2dOptions(arch.channels[1], arch.channels[2], 3).stride(2).padding(1));
    }
    const int spatial = pooled_ ? kPooledSpatial : kStridedSpatial;
    fc1_ = torch::nn::Linear(last * spatial * spatial, arch.hidden);
    fc2_ = torch::nn::Linear(arch.hidden, 1);
    register_module("conv1", conv1_);
    if (!pooled_) {
      register_module("conv2", conv2_);
      register_module("conv3", conv3_);
    }
    register_module("fc1", fc1_);
    register_module("fc2", fc2_);
    mean_ = register_buffer("label_mean", torch::zeros({1}));
    std_ = register_buffer("label_std", torch::ones({1}));
  }

  /// Normalised output [B] (what the loss sees during training).
  torch::Tensor raw(torch::Tensor x) {
    if (pooled_) {
      x = torch::avg_pool2d(x, kPoolFactor);
      x = torch::relu(conv1_(x));
    } else {
      x = torch::relu(conv1_(x));
      x = torch::relu(conv2_(x));
      x = torch::relu(conv3_(x));
    }
    x = torch::relu(fc1_(x.flatten(1)));
    return fc2_(x).squeeze(1);
  }
  /// H3 in label units [B].
  torch::Tensor forward(torch::Tensor x) { return raw(std::move(x)) * std_ + mean_; }

  void setLabelScale(float mean, float std) {
    torch::NoGradGuard no_grad;
    mean_.fill_(mean);
    std_.fill_(std);
  }

  [[nodiscard]] const torch::nn::Conv2d& conv1() const { return conv1_; }
  [[nodiscard]] const torch::nn::Linear& fc1() const { return fc1_; }
  [[nodiscard]] const torch::nn::Linear& fc2() const { return fc2_; }
  [[nodiscard]] float labelMean() const { return mean_.item<float>(); }
  [[nodiscard]] float labelStd() const { return std_.item<float>(); }

  /// kPooledCnn: 50 -> 10 through the pool, -> 5 through the convolution.
  static constexpr int kPooledSpatial = kPooledSide / 2;
  /// kStridedCnn: 50 -> 25 -> 13 -> 7 through the three convolutions.
  static constexpr int kStridedSpatial = 7;

 private:
  bool pooled_;
  torch::nn::Conv2d conv1_{nullptr};
  torch::nn::Conv2d conv2_{nullptr};
  torch::nn::Conv2d conv3_{nullptr};
  torch::nn::Linear fc1_{nullptr};
  torch::nn::Linear fc2_{nullptr};
  torch::Tensor mean_;
  torch::Tensor std_;
};
TORCH_MODULE(Net);

/// The card's architecture.layers text of a layout.
inline const char* architectureText(const std::string& name) {
  if (name == kPooledCnn) {
    return "avg pool 5x5 (fixed) to [2 x 10 x 10], conv 3x3/2 pad 1 + ReLU, flatten [c1 x 5 x 5], "
           "linear + ReLU, linear -> 1; output * label_std + label_mean";
  }
  return "conv 5x5 stride 2 pad 2 + ReLU, conv 3x3/2 pad 1 + ReLU, conv 3x3/2 pad 1 + ReLU, "
         "flatten [c3 x 7 x 7], linear + ReLU, linear -> 1; output * label_std + label_mean";
}

}  // namespace scout::learn
