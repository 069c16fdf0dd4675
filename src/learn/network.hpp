#pragma once
// scout's H3 network as a libtorch module (private to scout_learn: the only
// header that includes libtorch, used by its two translation units).

#include <torch/torch.h>

#include "scout/learn/model.hpp"
#include "scout/learn/state.hpp"

namespace scout::learn {

class NetImpl : public torch::nn::Module {
 public:
  explicit NetImpl(const NetworkArch& arch)
      : conv1_(torch::nn::Conv2dOptions(kStateChannels, arch.channels[0], 5).stride(2).padding(2)),
        conv2_(
            torch::nn::Conv2dOptions(arch.channels[0], arch.channels[1], 3).stride(2).padding(1)),
        conv3_(
            torch::nn::Conv2dOptions(arch.channels[1], arch.channels[2], 3).stride(2).padding(1)),
        fc1_(arch.channels[2] * kSpatial * kSpatial, arch.hidden),
        fc2_(arch.hidden, 1) {
    register_module("conv1", conv1_);
    register_module("conv2", conv2_);
    register_module("conv3", conv3_);
    register_module("fc1", fc1_);
    register_module("fc2", fc2_);
    mean_ = register_buffer("label_mean", torch::zeros({1}));
    std_ = register_buffer("label_std", torch::ones({1}));
  }

  /// Normalised output [B] (what the loss sees during training).
  torch::Tensor raw(torch::Tensor x) {
    x = torch::relu(conv1_(x));
    x = torch::relu(conv2_(x));
    x = torch::relu(conv3_(x));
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

  /// 50 -> 25 -> 13 -> 7 through the three stride-2 convolutions.
  static constexpr int kSpatial = 7;

 private:
  torch::nn::Conv2d conv1_;
  torch::nn::Conv2d conv2_;
  torch::nn::Conv2d conv3_;
  torch::nn::Linear fc1_;
  torch::nn::Linear fc2_;
  torch::Tensor mean_;
  torch::Tensor std_;
};
TORCH_MODULE(Net);

inline constexpr const char* kScoutCnnFormat = "scout-cnn";
inline constexpr const char* kTorchScriptFormat = "torchscript";
inline constexpr const char* kArchitectureText =
    "conv 5x5 stride 2 pad 2 + ReLU, conv 3x3/2 pad 1 + ReLU, conv 3x3/2 pad 1 + ReLU, "
    "flatten [c3 x 7 x 7], linear + ReLU, linear -> 1; output * label_std + label_mean";

}  // namespace scout::learn
