// The parts of the model and training interfaces that need no libtorch, so
// they exist (and validate) in builds without it.
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "scout/core/error.hpp"
#include "scout/learn/model.hpp"
#include "scout/learn/state.hpp"
#include "scout/learn/train.hpp"

namespace scout::learn {

std::filesystem::path modelCardPath(const std::filesystem::path& model) {
  std::filesystem::path card = model;
  card.replace_extension(".card.json");
  return card;
}

std::vector<int> NetworkArch::defaultChannels(const std::string& name) {
  if (name == kStridedCnn) return {8, 16, 16};
  return {8};
}

void NetworkArch::validate() const {
  if (name != kPooledCnn && name != kStridedCnn) {
    throw ParameterError("architecture", name,
                         std::string(kPooledCnn) + " or " + std::string(kStridedCnn));
  }
  const std::size_t convolutions = name == kPooledCnn ? 1 : 3;
  if (channels.size() != convolutions) {
    throw ParameterError("channels", std::to_string(channels.size()) + " numbers",
                         std::to_string(convolutions) + " (one per convolution of " + name + ")");
  }
  for (std::size_t i = 0; i < channels.size(); ++i) {
    requireInRange("channels " + std::to_string(i + 1), channels[i], 1, 256);
  }
  requireInRange("hidden", hidden, 1, 4096);
}

ModelCard readModelCard(const std::filesystem::path& card_path) {
  using Json = nlohmann::json;
  const std::string file = card_path.string();
  ModelCard card;
  {
    std::ifstream in(card_path, std::ios::binary);
    if (!in) throw ParseError(file, "cannot open the model card");
    std::ostringstream s;
    s << in.rdbuf();
    card.text = s.str();
  }
  Json json;
  try {
    json = Json::parse(card.text);
    card.kind = json.at("format").get<std::string>();
    card.d = json.at("d").get<int>();
  } catch (const nlohmann::json::exception& e) {
    throw ParseError(file, std::string("bad model card: ") + e.what());
  }
  if (card.kind != kScoutCnnFormat && card.kind != kTorchScriptFormat) {
    throw ParseError(file,
                     "format \"" + card.kind + "\": expected \"scout-cnn\" or \"torchscript\"");
  }
  try {
    validateStateSize(card.d);
  } catch (const ParameterError& e) {
    throw ParseError(file, e.what());
  }
  if (card.kind != kScoutCnnFormat) return card;
  try {
    const Json& a = json.at("architecture");
    // A card without a name is read as v1, the only layout before v2.
    card.arch.name = a.value("name", std::string(kStridedCnn));
    card.arch.channels = a.at("channels").get<std::vector<int>>();
    card.arch.hidden = a.at("hidden").get<int>();
  } catch (const nlohmann::json::exception& e) {
    throw ParseError(file, std::string("architecture: ") + e.what());
  }
  try {
    card.arch.validate();
  } catch (const ParameterError& e) {
    throw ParseError(file, std::string("architecture: ") + e.what());
  }
  return card;
}

void TrainParams::validate() const {
  arch.validate();
  requireInRange("epochs", epochs, 1, 10000);
  requireInRange("patience", patience, 1, 10000);
  requireInRange("batch", batch, 1, 65536);
  if (!(learning_rate > 0 && learning_rate <= 1)) {
    throw ParameterError("learning rate", formatNumber(learning_rate), "a value in (0, 1]");
  }
  if (!(val_fraction > 0 && val_fraction <= 0.9)) {
    throw ParameterError("validation fraction", formatNumber(val_fraction), "a value in (0, 0.9]");
  }
  requireInRange("threads", threads, 1, 256);
}

}  // namespace scout::learn
