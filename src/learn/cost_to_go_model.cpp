#include "scout/learn/cost_to_go_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "avx2_clones.hpp"
#include "scout/core/error.hpp"
#include "scout/planner/planner_registry.hpp"

namespace scout::learn {

namespace fs = std::filesystem;
using Json = nlohmann::json;

bool isCostToGoModelFile(const fs::path& path) {
  if (path.extension() != ".json") return false;
  std::ifstream in(path);
  if (!in) return false;
  try {
    const Json j = Json::parse(in);
    return j.is_object() && j.value("format", "") == kCostToGoFormat;
  } catch (const std::exception&) {
    return false;
  }
}

namespace {

std::vector<float> floats(const Json& j, const std::string& file, const std::string& key,
                          std::size_t expected) {
  if (!j.is_array() || j.size() != expected) {
    throw ParseError(file, key + ": expected an array of " + std::to_string(expected) + " numbers");
  }
  std::vector<float> out;
  out.reserve(expected);
  for (const Json& v : j) {
    if (!v.is_number()) throw ParseError(file, key + ": expected numbers only");
    // Beyond float's range the conversion would be undefined behaviour.
    const double d = v.get<double>();
    if (!(std::abs(d) <= std::numeric_limits<float>::max())) {
      throw ParseError(file, key + ": " + formatNumber(d) + " is beyond the range of float");
    }
    out.push_back(static_cast<float>(d));
  }
  return out;
}

}  // namespace

std::unique_ptr<CostToGoModel> CostToGoModel::load(const fs::path& path) {
  const std::string file = path.string();
  std::ifstream in(path);
  if (!in) throw ParseError(file, "cannot open the cost-to-go model");
  std::ostringstream text;
  text << in.rdbuf();
  Json j;
  try {
    j = Json::parse(text.str());
  } catch (const Json::parse_error& e) {
    throw ParseError(file, "byte " + std::to_string(e.byte) + ": not valid JSON");
  } catch (const Json::exception& e) {
    // A number beyond a double's range (out_of_range 406) is found while
    // parsing but is not a parse_error (found by fuzz_cost_to_go_model).
    throw ParseError(file, std::string("not valid JSON: ") + e.what());
  }
  // A key of the wrong JSON type (a string "format", a number for a layer)
  // makes nlohmann::json throw; it is reported like every other malformed key.
  try {
    if (!j.is_object() || j.value("format", "") != kCostToGoFormat) {
      throw ParseError(file, "format: expected \"" + std::string(kCostToGoFormat) + "\"");
    }
    if (j.value("version", 0) != 1) throw ParseError(file, "version: expected 1");
    // A model of the layout before the decision features reads the first 392
    // features; it is widened with zero weights so that one forward pass serves both.
    const int features = j.value("features", 0);
    if (features != kCostToGoFeatures && features != kCostToGoViewFeatures) {
      throw ParseError(file, "features: expected " + std::to_string(kCostToGoFeatures) + " (or " +
                                 std::to_string(kCostToGoViewFeatures) +
                                 ", the layout before the decision features)");
    }
    const auto widen = [](std::vector<float> values, float fill) {
      values.resize(kCostToGoFeatures, fill);
      return values;
    };
    auto model = std::make_unique<CostToGoModel>();
    model->path_ = path;
    model->mean_ = widen(floats(j.value("input_mean", Json()), file, "input_mean",
                                static_cast<std::size_t>(features)),
                         0.0f);
    const std::vector<float> std_dev = widen(
        floats(j.value("input_std", Json()), file, "input_std", static_cast<std::size_t>(features)),
        1.0f);
    for (const float s : std_dev) {
      if (!(s > 0)) throw ParseError(file, "input_std: expected positive numbers");
      model->inv_std_.push_back(1.0f / s);
    }
    const Json& layers = j.value("layers", Json());
    if (!layers.is_array() || layers.empty() || layers.size() > 8) {
      throw ParseError(file, "layers: expected an array of 1 .. 8 layers");
    }
    int inputs = features;
    for (std::size_t l = 0; l < layers.size(); ++l) {
      const std::string key = "layers[" + std::to_string(l) + "]";
      const Json& weight = layers[l].value("weight", Json());
      if (!weight.is_array() || weight.empty() || weight.size() > 4096) {
        throw ParseError(file, key + ".weight: expected 1 .. 4096 rows");
      }
      Layer layer;
      layer.inputs = inputs;
      layer.outputs = static_cast<int>(weight.size());
      for (std::size_t r = 0; r < weight.size(); ++r) {
        const std::vector<float> row =
            floats(weight[r], file, key + ".weight[" + std::to_string(r) + "]",
                   static_cast<std::size_t>(inputs));
        layer.weight.insert(layer.weight.end(), row.begin(), row.end());
        if (l == 0) layer.weight.resize(layer.weight.size() + (kCostToGoFeatures - features), 0.0f);
      }
      if (l == 0) layer.inputs = kCostToGoFeatures;
      layer.bias = floats(layers[l].value("bias", Json()), file, key + ".bias",
                          static_cast<std::size_t>(layer.outputs));
      inputs = layer.outputs;
      model->layers_.push_back(std::move(layer));
    }
    if (inputs != 1) throw ParseError(file, "layers: the last layer must have 1 output");
    const Json& scale = j.value("output_scale", Json());
    const Json& shift = j.value("output_shift", Json());
    if (!scale.is_number() || !shift.is_number()) {
      throw ParseError(file, "output_scale, output_shift: expected numbers");
    }
    model->scale_ = scale.get<double>();
    model->shift_ = shift.get<double>();
    model->card_text_ = j.value("card", Json::object()).dump();
    for (Layer& layer : model->layers_) {
      layer.nz_begin.push_back(0);
      for (int o = 0; o < layer.outputs; ++o) {
        for (int k = 0; k < layer.inputs; ++k) {
          const float w = layer.weight[static_cast<std::size_t>(o) * layer.inputs + k];
          if (w == 0.0f) continue;
          layer.nz_input.push_back(k);
          layer.nz_weight.push_back(w);
        }
        layer.nz_begin.push_back(layer.nz_input.size());
      }
    }
    // The inputs with a non-zero first-layer weight, from its compressed rows.
    std::vector<int>& used = model->used_inputs_;
    std::vector<int>& first_inputs = model->layers_.front().nz_input;
    used = first_inputs;
    std::sort(used.begin(), used.end());
    used.erase(std::unique(used.begin(), used.end()), used.end());
    model->used_views_ = viewsOfInputs(model->used_inputs_);
    // The first layer reads the compact input block, one row per used input.
    for (int& k : first_inputs) {
      k = static_cast<int>(std::lower_bound(used.begin(), used.end(), k) - used.begin());
    }
    return model;
  } catch (const nlohmann::json::exception& e) {
    throw ParseError(file, std::string("malformed cost-to-go model: ") + e.what());
  }
}

namespace {

// Candidates go through a layer in groups of kLanes: a group's sums stay in
// vector registers while the output's inputs are read, instead of a load and
// a store of every sum for every weight. The activation rows are padded to
// whole groups. GCC did not vectorise the plain loop over a group's lanes,
// hence the vector type (GCC's and Clang's extension: element-wise
// operations, a scalar operand broadcast), which leaves each lane's
// arithmetic, a product then a sum, as it was.
constexpr std::size_t kLanes = 32;
// A group is kParts vectors of one AVX2 register each (GCC spilled a vector
// of a whole group to the stack).
constexpr std::size_t kParts = 4;
using Lanes = float __attribute__((vector_size(kLanes / kParts * sizeof(float))));

std::size_t paddedBatch(std::size_t n) { return (n + kLanes - 1) / kLanes * kLanes; }

// One layer over a batch of candidates, feature-major (value k of candidate i
// at k stride + i, stride a multiple of kLanes). Each candidate sums its
// inputs in input order (then the bias), the order of a plain per-candidate
// loop. Zero weights are skipped: they add nothing to a finite sum.
SCOUT_AVX2_CLONES
void denseLayer(const CostToGoModel::Layer& layer, const float* in, float* out, std::size_t stride,
                bool relu) {
  for (int o = 0; o < layer.outputs; ++o) {
    const std::size_t begin = layer.nz_begin[static_cast<std::size_t>(o)];
    const std::size_t end = layer.nz_begin[static_cast<std::size_t>(o) + 1];
    const float b = layer.bias[static_cast<std::size_t>(o)];
    for (std::size_t group = 0; group < stride; group += kLanes) {
      Lanes acc[kParts] = {};
      for (std::size_t e = begin; e < end; ++e) {
        const float* x = in + static_cast<std::size_t>(layer.nz_input[e]) * stride + group;
        const float w = layer.nz_weight[e];
        for (std::size_t part = 0; part < kParts; ++part) {
          Lanes xs;
          std::memcpy(&xs, x + part * (kLanes / kParts), sizeof xs);
          acc[part] += w * xs;
        }
      }
      float* y = out + static_cast<std::size_t>(o) * stride + group;
      for (std::size_t part = 0; part < kParts; ++part) {
        acc[part] += b;
        std::memcpy(y + part * (kLanes / kParts), &acc[part], sizeof acc[part]);
      }
      if (relu) {
        for (std::size_t i = 0; i < kLanes; ++i) y[i] = std::max(y[i], 0.0f);
      }
    }
  }
}

}  // namespace

void CostToGoModel::predictFeatures(std::span<const float> features, std::span<double> out) {
  requireSize("cost-to-go features", features.size(), out.size() * kCostToGoFeatures);
  const std::size_t n = out.size();
  if (n == 0) return;
  // Only the inputs the first layer reads are normalised, each into its row of
  // the compact block. The padding lanes hold zeros: their outputs are
  // computed and never read.
  const std::size_t stride = paddedBatch(n);
  // Buffers only grow: a resize down and up again would zero-fill them at
  // every decision, and every value read is written first.
  const auto reserve = [](std::vector<float>& v, std::size_t size) {
    if (v.size() < size) v.resize(size);
  };
  reserve(inputs_, used_inputs_.size() * stride);
  for (std::size_t row = 0; row < used_inputs_.size(); ++row) {
    const auto u = static_cast<std::size_t>(used_inputs_[row]);
    float* x = inputs_.data() + row * stride;
    for (std::size_t i = 0; i < n; ++i) {
      x[i] = (features[i * kCostToGoFeatures + u] - mean_[u]) * inv_std_[u];
    }
    std::fill(x + n, x + stride, 0.0f);
  }
  const float* in = inputs_.data();
  for (std::size_t l = 0; l < layers_.size(); ++l) {
    const Layer& layer = layers_[l];
    std::vector<float>& next = activations_[l % 2];
    reserve(next, static_cast<std::size_t>(layer.outputs) * stride);
    denseLayer(layer, in, next.data(), stride, l + 1 != layers_.size());
    in = next.data();
  }
  const float* y = in;
  for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<double>(y[i]) * scale_ + shift_;
}

void CostToGoModel::setSensor(const SensorModel& sensor) {
  features_.setGainScale(1.0 / footprintBetaScale(sensor));
}

void CostToGoModel::predict(const Belief& belief, std::span<const Candidate> candidates,
                            std::span<double> h3) {
  requireSize("H3 outputs", h3.size(), candidates.size());
  buffer_.resize(candidates.size() * kCostToGoFeatures);
  features_.compute(belief, candidates, buffer_, used_views_);
  predictFeatures(buffer_, h3);
  for (double& v : h3) v = -v;
}

void CostToGoModel::referencePredict(const Belief& belief, std::span<const Candidate> candidates,
                                     std::span<double> h3) const {
  requireSize("H3 outputs", h3.size(), candidates.size());
  std::vector<float> features(candidates.size() * kCostToGoFeatures);
  referenceCostToGoFeatures(belief, candidates, features, features_.gainScale());
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    std::vector<double> x(kCostToGoFeatures);
    for (std::size_t k = 0; k < x.size(); ++k) {
      x[k] = (static_cast<double>(features[i * kCostToGoFeatures + k]) - mean_[k]) *
             static_cast<double>(inv_std_[k]);
    }
    for (std::size_t l = 0; l < layers_.size(); ++l) {
      const Layer& layer = layers_[l];
      std::vector<double> next(static_cast<std::size_t>(layer.outputs));
      for (std::size_t o = 0; o < next.size(); ++o) {
        double acc = layer.bias[o];
        for (std::size_t k = 0; k < x.size(); ++k) {
          acc += static_cast<double>(layer.weight[o * x.size() + k]) * x[k];
        }
        next[o] = l + 1 == layers_.size() ? acc : std::max(acc, 0.0);
      }
      x = std::move(next);
    }
    h3[i] = -(x[0] * scale_ + shift_);
  }
}

}  // namespace scout::learn
