// Without libtorch (SCOUT_WITH_TORCH=OFF) the oracle and datasets work, and
// training and inference say why they cannot.
#include "scout/core/error.hpp"
#include "scout/learn/model.hpp"
#include "scout/learn/train.hpp"

namespace scout::learn {

namespace {
[[noreturn]] void unavailable(const std::string& what) {
  throw Error(what + " needs libtorch: scout was built with SCOUT_WITH_TORCH=OFF");
}
}  // namespace

struct LearnedModel::Impl {};
LearnedModel::LearnedModel(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
LearnedModel::~LearnedModel() = default;
std::string LearnedModel::name() const { return "unavailable"; }
void LearnedModel::predict(const Belief&, std::span<const Candidate>, std::span<double>) {
  unavailable("H3 inference");
}
void LearnedModel::predictStates(std::span<const float>, std::span<double>) {
  unavailable("H3 inference");
}
int LearnedModel::d() const noexcept { return 0; }
const std::string& LearnedModel::kind() const noexcept {
  static const std::string none;
  return none;
}
const std::filesystem::path& LearnedModel::path() const noexcept {
  static const std::filesystem::path none;
  return none;
}
const std::string& LearnedModel::cardText() const noexcept { return kind(); }

std::unique_ptr<LearnedModel> loadModel(const std::filesystem::path& path,
                                        const ModelLoadOptions&) {
  unavailable("loading the H3 model " + path.string());
}

TrainResult trainModel(const Dataset&, const std::filesystem::path&, const TrainParams&,
                       const std::filesystem::path&,
                       const std::function<void(const EpochReport&)>&) {
  unavailable("training");
}

}  // namespace scout::learn
