#pragma once
/// H3 from a trained network: a FutureReturnModel that cuts every candidate's
/// state (state.hpp) and evaluates all candidates of a decision in one batch.
///
/// Two kinds of model file, both with the input contract
/// [B, 2, 50, 50] float (0 / 1) -> [B] or [B, 1] float (H3 in label units):
///  - scout's own (`scout train`): weights saved with torch::save, and a card
///    NAME.card.json beside the file (format "scout-cnn") that gives the
///    architecture, d, T and how the model was made;
///  - TorchScript exported from Python with torch.jit.save. Its card is
///    optional (format "torchscript", with at least "d"); without one the
///    caller must name d.
/// Loading checks everything before a run starts: the file exists and loads,
/// the card's d equals the planner's, and a probe batch gives outputs of the
/// right shape. Failures throw scout::Error with the file and what is wrong.
///
/// Threads: libtorch's intra-op thread count is process-wide; loadModel sets
/// it to `threads` (1 by default: a decision's batch is small, and parallel
/// experiments run one planner per core).

#include <array>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "scout/heuristic/future_return.hpp"

namespace scout::learn {

/// The card beside a model file: "dir/model.pt" -> "dir/model.card.json".
std::filesystem::path modelCardPath(const std::filesystem::path& model);

/// scout's CNN: three strided convolutions (5x5/2, 3x3/2, 3x3/2, ReLU) taking
/// [2, 50, 50] to [c3, 7, 7], one hidden fully connected layer (ReLU), one
/// output; the output is de-normalised (times the training labels' std, plus
/// their mean) inside the network, so it is in label units.
struct NetworkArch {
  std::array<int, 3> channels{8, 16, 16};  ///< per convolution, 1 .. 256
  int hidden = 32;                         ///< fully connected width, 1 .. 4096
  void validate() const;
};

struct ModelLoadOptions {
  /// The planner's state size d [cells]; 0 takes the card's. A card that says
  /// otherwise is refused. Required for a TorchScript file without a card.
  int d = 0;
  int threads = 1;  ///< libtorch intra-op threads, 1 .. 256 (process-wide)
};

class LearnedModel final : public FutureReturnModel {
 public:
  struct Impl;
  explicit LearnedModel(std::unique_ptr<Impl> impl);
  ~LearnedModel() override;
  LearnedModel(const LearnedModel&) = delete;
  LearnedModel& operator=(const LearnedModel&) = delete;

  [[nodiscard]] std::string name() const override;
  void predict(const Belief& belief, std::span<const Candidate> candidates,
               std::span<double> h3) override;
  /// Evaluates ready-made states: out.size() states of kStateValues floats each.
  void predictStates(std::span<const float> states, std::span<double> out);

  [[nodiscard]] int d() const noexcept;
  /// "scout-cnn" or "torchscript".
  [[nodiscard]] const std::string& kind() const noexcept;
  [[nodiscard]] const std::filesystem::path& path() const noexcept;
  /// The card's text ("" when a TorchScript file has none).
  [[nodiscard]] const std::string& cardText() const noexcept;

 private:
  std::unique_ptr<Impl> impl_;
  std::vector<float> buffer_;
};

/// Loads and checks a model (see the file comment). Throws scout::Error.
std::unique_ptr<LearnedModel> loadModel(const std::filesystem::path& path,
                                        const ModelLoadOptions& options = {});

}  // namespace scout::learn
