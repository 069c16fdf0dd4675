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

#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "scout/heuristic/future_return.hpp"

namespace scout::learn {

/// The card beside a model file: "dir/model.pt" -> "dir/model.card.json".
std::filesystem::path modelCardPath(const std::filesystem::path& model);

/// The card formats: scout's own weights and TorchScript.
inline constexpr const char* kScoutCnnFormat = "scout-cnn";
inline constexpr const char* kTorchScriptFormat = "torchscript";

/// scout's CNN, in one of two layouts (the card's architecture.name):
///  - "scout-cnn-v2" (kPooledCnn, the default): a fixed 5 x 5 average pool
///    takes [2, 50, 50] to [2, 10, 10]; one convolution 3x3 stride 2 pad 1
///    (ReLU) to [c, 5, 5]; one hidden fully connected layer (ReLU); one output.
///    About 6 600 parameters and 10 000 multiply-adds per candidate, so a
///    decision's batch costs microseconds. The planner runs it with scout's own
///    forward pass (pooled_cnn.hpp, checked against libtorch's).
///  - "scout-cnn-v1" (kStridedCnn): three strided convolutions (5x5/2, 3x3/2,
///    3x3/2, ReLU) to [c3, 7, 7], then the same two fully connected layers.
///    About 580 000 multiply-adds per candidate; it runs in libtorch.
/// Either way the output is de-normalised (times the training labels' std,
/// plus their mean) inside the network, so it is in label units.
inline constexpr const char* kPooledCnn = "scout-cnn-v2";
inline constexpr const char* kStridedCnn = "scout-cnn-v1";

struct NetworkArch {
  std::string name = kPooledCnn;  ///< kPooledCnn or kStridedCnn
  /// Per convolution, each 1 .. 256: one number for kPooledCnn, three for
  /// kStridedCnn.
  std::vector<int> channels{8};
  int hidden = 32;  ///< fully connected width, 1 .. 4096
  /// The default channels of a layout: {8} or {8, 16, 16}.
  static std::vector<int> defaultChannels(const std::string& name);
  void validate() const;
};

/// What a model card says.
struct ModelCard {
  std::string text;  ///< the card as read
  std::string kind;  ///< kScoutCnnFormat or kTorchScriptFormat
  int d = 0;         ///< state size [cells], valid (validateStateSize)
  NetworkArch arch;  ///< the layout (a kScoutCnnFormat card only; default otherwise)
};

/// Reads and checks a model card (no libtorch needed). Throws ParseError naming
/// the card for a missing or unreadable file, bad JSON, a missing or mistyped
/// key, an unknown format, a d out of range or a bad architecture.
ModelCard readModelCard(const std::filesystem::path& card_path);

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
  /// Evaluates ready-made states: out.size() states of kStateValues floats each,
  /// always in libtorch (for a kPooledCnn model this is the reference that
  /// predict's own forward pass is tested against).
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
