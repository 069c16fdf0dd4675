#pragma once
/// The learned cost-to-go model of the "learned" planner: a small
/// fully connected network over a candidate's CostToGoFeatures
/// (cost_to_go_features.hpp) that predicts its centred cost-to-go, the total
/// steps to full coverage after choosing it minus the mean of its decision's
/// candidates [steps]. As a FutureReturnModel it writes H3 = -prediction, so
/// the frontier planner with weights 0 : 0 : 1 picks the candidate predicted
/// cheapest, and alpha, beta mix in H1 and H2.
///
/// File: JSON (format "scout-ctg", `scripts/train_cost_to_go.py` writes it):
///   {"format": "scout-ctg", "version": 1, "features": F,
///    "input_mean": [F], "input_std": [F],
///    "layers": [{"weight": [[out x in]], "bias": [out]}, ...],  ReLU between
///    "output_scale": s, "output_shift": m, "card": {...how it was made}}
/// F is 402, or 392 for a model of the layout before the decision features
/// (it reads the first 392; its weights are widened with zeros on load).
/// `scripts/ensemble_cost_to_go.py` writes the mean of several such networks
/// as one (block-diagonal) network of the same format.
/// The prediction is (network output) * s + m. The forward pass is scout's own:
/// a decision's candidates go through each layer together, the inner loop over
/// candidates, each candidate accumulating in float in input order and
/// skipping zero weights; referencePredict runs the same network in double
/// precision on features computed by the reference path.

#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "scout/heuristic/future_return.hpp"
#include "scout/learn/cost_to_go_features.hpp"

namespace scout::learn {

inline constexpr const char* kCostToGoFormat = "scout-ctg";

/// Whether `path` names a cost-to-go model (a ".json" file whose format is
/// scout-ctg); false for anything else, without throwing.
bool isCostToGoModelFile(const std::filesystem::path& path);

class CostToGoModel final : public FutureReturnModel {
 public:
  struct Layer {
    int inputs = 0;
    int outputs = 0;
    std::vector<float> weight;  ///< outputs x inputs, row-major
    std::vector<float> bias;    ///< outputs
    /// The non-zero weights by output (compressed rows): output o reads
    /// inputs nz_input[nz_begin[o] .. nz_begin[o + 1]) with weights nz_weight.
    /// An averaged ensemble (scripts/ensemble_cost_to_go.py) is block-diagonal,
    /// and a model trained on a few feature groups reads few inputs. The
    /// first layer's nz_input are rows of the compact input block (the
    /// position of the feature in used_inputs_), not feature numbers.
    std::vector<std::size_t> nz_begin;
    std::vector<int> nz_input;
    std::vector<float> nz_weight;
  };

  /// Reads and checks a model file. Throws ParseError naming the file and the
  /// key for a malformed one.
  static std::unique_ptr<CostToGoModel> load(const std::filesystem::path& path);

  [[nodiscard]] std::string name() const override {
    return "cost-to-go:" + path_.filename().string();
  }
  void predict(const Belief& belief, std::span<const Candidate> candidates,
               std::span<double> h3) override;
  /// Gains in the features are scaled by 49 / A (cost_to_go_features.hpp): 1
  /// at the paper's 7 x 7 square, where the shipped model was trained.
  void setSensor(const SensorModel& sensor) override;
  /// Predicted centred cost-to-go [steps] of ready-made feature rows.
  void predictFeatures(std::span<const float> features, std::span<double> out);
  /// The plain path: reference features, double-precision network, H3 as
  /// predict() writes it.
  void referencePredict(const Belief& belief, std::span<const Candidate> candidates,
                        std::span<double> h3) const;

  [[nodiscard]] const std::filesystem::path& path() const noexcept { return path_; }
  [[nodiscard]] const std::string& cardText() const noexcept { return card_text_; }

 private:
  std::filesystem::path path_;
  std::string card_text_;
  std::vector<float> mean_;
  std::vector<float> inv_std_;
  std::vector<Layer> layers_;
  std::vector<int> used_inputs_;  // inputs with a non-zero first-layer weight
  CostToGoViews used_views_;      // the views holding one of them
  double scale_ = 1;
  double shift_ = 0;
  CostToGoFeatures features_;
  std::vector<float> buffer_;
  // Feature-major: value k of candidate i at k stride + i. The inputs hold
  // one row per used input, apart from the layers' ping-pong pair.
  std::vector<float> inputs_;
  std::vector<float> activations_[2];
};

}  // namespace scout::learn
