// Loading and running H3 models (scout's own and TorchScript) with libtorch.
#include <torch/script.h>

#include <cmath>
#include <optional>

#include "network.hpp"
#include "pooled_cnn.hpp"
#include "scout/core/error.hpp"
#include "scout/learn/model.hpp"
#include "scout/learn/pooled_state.hpp"
#include "scout/learn/state.hpp"

namespace scout::learn {

namespace fs = std::filesystem;

struct LearnedModel::Impl {
  fs::path path;
  std::string kind;
  std::string card_text;
  int d = 0;
  Net net{nullptr};
  torch::jit::script::Module script;
  /// The planner's forward pass of a kPooledCnn model (empty otherwise).
  std::optional<PooledCnn> fast;
  std::optional<PooledStateCutter> cutter;

  torch::Tensor run(const torch::Tensor& x) {
    if (kind == kScoutCnnFormat) return net->forward(x);
    return script.forward({x}).toTensor();
  }
};

namespace {

// The first line of a libtorch message (the rest is a C++ backtrace).
std::string firstLine(const std::string& what) { return what.substr(0, what.find('\n')); }

std::vector<float> values(const torch::Tensor& t) {
  const torch::Tensor c = t.detach().to(torch::kFloat32).contiguous();
  return {c.data_ptr<float>(), c.data_ptr<float>() + c.numel()};
}

PooledCnn pooledCnnOf(Net& net, const NetworkArch& arch) {
  PooledCnn::Weights w;
  w.channels = arch.channels[0];
  w.hidden = arch.hidden;
  w.conv_weight = values(net->conv1()->weight);
  w.conv_bias = values(net->conv1()->bias);
  w.fc1_weight = values(net->fc1()->weight);
  w.fc1_bias = values(net->fc1()->bias);
  w.fc2_weight = values(net->fc2()->weight);
  w.fc2_bias = values(net->fc2()->bias).at(0);
  w.label_mean = net->labelMean();
  w.label_std = net->labelStd();
  return PooledCnn(w);
}

}  // namespace

LearnedModel::LearnedModel(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
LearnedModel::~LearnedModel() = default;

std::string LearnedModel::name() const { return "learned:" + impl_->path.filename().string(); }
int LearnedModel::d() const noexcept { return impl_->d; }
const std::string& LearnedModel::kind() const noexcept { return impl_->kind; }
const fs::path& LearnedModel::path() const noexcept { return impl_->path; }
const std::string& LearnedModel::cardText() const noexcept { return impl_->card_text; }

void LearnedModel::predictStates(std::span<const float> states, std::span<double> out) {
  const std::size_t batch = out.size();
  if (states.size() != batch * kStateValues) {
    throw ParameterError("states size", std::to_string(states.size()),
                         std::to_string(batch) + " x " + std::to_string(kStateValues) + " floats");
  }
  if (batch == 0) return;
  const c10::InferenceMode guard;
  // from_blob does not copy: the tensor reads the caller's floats in place.
  const torch::Tensor x = torch::from_blob(
      const_cast<float*>(states.data()),
      {static_cast<std::int64_t>(batch), kStateChannels, kStateSide, kStateSide}, torch::kFloat32);
  torch::Tensor y;
  try {
    y = impl_->run(x).to(torch::kFloat32).contiguous();
  } catch (const c10::Error& e) {
    throw Error(impl_->path.string() + ": model failed on a batch of " + std::to_string(batch) +
                " states [B, 2, 50, 50]: " + firstLine(e.what()));
  } catch (const std::exception& e) {
    throw Error(impl_->path.string() + ": model failed on a batch of " + std::to_string(batch) +
                " states [B, 2, 50, 50]: " + firstLine(e.what()));
  }
  const bool ok = (y.dim() == 1 && y.size(0) == static_cast<std::int64_t>(batch)) ||
                  (y.dim() == 2 && y.size(0) == static_cast<std::int64_t>(batch) && y.size(1) == 1);
  if (!ok) {
    std::ostringstream shape;
    shape << y.sizes();
    throw Error(impl_->path.string() + ": model output has shape " + shape.str() + ": expected [" +
                std::to_string(batch) + "] or [" + std::to_string(batch) + ", 1] for a batch of " +
                std::to_string(batch));
  }
  const float* v = y.data_ptr<float>();
  for (std::size_t i = 0; i < batch; ++i) out[i] = v[i];
}

void LearnedModel::predict(const Belief& belief, std::span<const Candidate> candidates,
                           std::span<double> h3) {
  if (h3.size() != candidates.size()) {
    throw ParameterError("h3 size", std::to_string(h3.size()),
                         std::to_string(candidates.size()) + " (one per candidate)");
  }
  if (impl_->fast) {
    buffer_.resize(candidates.size() * kPooledValues);
    impl_->cutter->cut(belief, candidates, buffer_);
    impl_->fast->forward(buffer_, h3);
    return;
  }
  buffer_.resize(candidates.size() * kStateValues);
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    extractState(belief, candidates[i], impl_->d,
                 std::span<float>(buffer_.data() + i * kStateValues, kStateValues));
  }
  predictStates(buffer_, h3);
}

std::unique_ptr<LearnedModel> loadModel(const fs::path& path, const ModelLoadOptions& options) {
  requireInRange("model threads", options.threads, 1, 256);
  if (options.d != 0) validateStateSize(options.d);
  const std::string file = path.string();
  if (!fs::is_regular_file(path)) throw Error("H3 model " + file + ": no such file");
  auto impl = std::make_unique<LearnedModel::Impl>();
  impl->path = path;
  const fs::path card_path = modelCardPath(path);
  NetworkArch arch;
  if (fs::exists(card_path)) {
    ModelCard card = readModelCard(card_path);
    impl->card_text = std::move(card.text);
    impl->kind = card.kind;
    impl->d = card.d;
    arch = card.arch;
    if (options.d != 0 && options.d != impl->d) {
      throw Error("H3 model " + file +
                  " was trained for state size d = " + std::to_string(impl->d) + " (" +
                  card_path.string() + "), but the planner uses d = " + std::to_string(options.d) +
                  ": use a model trained with that d, or run with d = " + std::to_string(impl->d));
    }
  } else {
    impl->kind = kTorchScriptFormat;
    if (options.d == 0) {
      throw Error("H3 model " + file + " has no card (" + card_path.string() +
                  "): name its state size d explicitly, or write a card with \"format\": "
                  "\"torchscript\" and \"d\"");
    }
    impl->d = options.d;
  }
  torch::set_num_threads(options.threads);
  try {
    if (impl->kind == kScoutCnnFormat) {
      impl->net = Net(arch);
      torch::load(impl->net, file);
      impl->net->eval();
      if (arch.name == kPooledCnn) {
        impl->fast.emplace(pooledCnnOf(impl->net, arch));
        impl->cutter.emplace(impl->d);
      }
    } else {
      impl->script = torch::jit::load(file);
      impl->script.eval();
    }
  } catch (const c10::Error& e) {
    throw Error("H3 model " + file + ": cannot be loaded as a " + impl->kind +
                " model (corrupt, or not what its card says): " + firstLine(e.what()));
  } catch (const std::exception& e) {
    throw Error("H3 model " + file + ": cannot be loaded as a " + impl->kind +
                " model: " + firstLine(e.what()));
  }
  auto model = std::make_unique<LearnedModel>(std::move(impl));
  // A probe batch, so a model with the wrong input or output contract fails
  // here and not in the middle of a run.
  std::vector<float> probe(2 * kStateValues, 0.0F);
  std::fill(probe.begin() + kStateValues, probe.end(), 1.0F);
  std::vector<double> out(2);
  model->predictStates(probe, out);
  for (const double v : out) {
    if (!std::isfinite(v)) throw Error("H3 model " + file + ": gives a non-finite output");
  }
  return model;
}

}  // namespace scout::learn
