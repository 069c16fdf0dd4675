#include "studies/paper/models.hpp"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "scout/learn/dataset.hpp"
#include "scout/learn/model.hpp"
#include "scout/learn/train.hpp"

namespace scout::paper {

namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The card as JSON; discarded (is_discarded()) when missing or malformed.
nlohmann::json readCard(const std::filesystem::path& model) {
  std::ifstream in(learn::modelCardPath(model));
  if (!in) return nlohmann::json(nlohmann::json::value_t::discarded);
  return nlohmann::json::parse(in, nullptr, false);
}

template <typename... Args>
std::string format(const char* text, Args... args) {
  char line[512];
  std::snprintf(line, sizeof line, text, args...);
  return line;
}

}  // namespace

std::string ModelRecipe::tag() const {
  return "d" + std::to_string(d) + "_T" + std::to_string(horizon);
}

ModelRecipe shippedRecipe(int d) {
  ModelRecipe r;
  r.d = d;
  return r;
}

ModelRecipe quickRecipe(int d, int horizon) {
  ModelRecipe r;
  r.d = d;
  r.horizon = horizon;
  r.maps = 8;
  r.every = 4;
  r.epochs = 4;
  r.patience = 2;
  r.max_samples = 0;
  return r;
}

ModelRecipe horizonRecipe(int horizon) {
  ModelRecipe r;
  r.horizon = horizon;
  r.maps = 60;
  r.every = 4;
  r.max_samples = 0;
  return r;
}

double cardValMse(const std::filesystem::path& model) {
  const nlohmann::json card = readCard(model);
  if (card.is_discarded() || !card.contains("metrics")) return kNoValue;
  return card["metrics"].value("val_mse", kNoValue);
}

bool modelIsCurrent(const std::filesystem::path& model, const std::string& data_card_hash) {
  const nlohmann::json card = readCard(model);
  if (card.is_discarded() || !card.contains("data") || !card.contains("architecture")) {
    return false;
  }
  return card["data"].value("card_hash", "") == data_card_hash &&
         card["architecture"].value("name", "") == learn::NetworkArch{}.name;
}

BuiltModel ensureModel(const std::filesystem::path& dir, const ModelRecipe& r, int jobs,
                       const ModelLog& log) {
  const std::string tag = r.tag();
  const std::filesystem::path data = dir / ("data_" + tag);
  const std::filesystem::path model = dir / ("h3_" + tag + ".pt");
  std::filesystem::create_directories(dir);
  learn::DatasetParams p;
  p.maps = r.maps;
  p.d = r.d;
  p.oracle.horizon = r.horizon;
  p.oracle.sensor.radius = 3;
  p.every = r.every;
  p.jobs = jobs;
  const auto t0 = std::chrono::steady_clock::now();
  const auto progress = [&](const learn::DatasetMapReport& m, std::size_t done, std::size_t total) {
    if (log) {
      log(format("dataset %s: map %zu/%zu, %zu samples, %.1f s", tag.c_str(), done, total,
                 m.samples, secondsSince(t0)));
    }
  };
  const learn::DatasetSummary made = learn::generateDataset(p, data, progress);
  const learn::Dataset dataset = learn::loadDataset(data);
  if (log && !made.already_complete) {
    log(format("dataset %s: %zu samples in %.1f s", tag.c_str(), dataset.size(), secondsSince(t0)));
  }
  if (!std::filesystem::exists(model) || !modelIsCurrent(model, dataset.card_hash)) {
    learn::TrainParams t;
    t.epochs = r.epochs;
    t.patience = r.patience;
    t.max_samples = r.max_samples;
    t.seed = 1;
    t.threads = 1;
    const auto t1 = std::chrono::steady_clock::now();
    const learn::TrainResult result = learn::trainModel(dataset, data, t, model);
    if (log) {
      log(format("model %s: val MSE %.4g (predicting the mean %.4g), %.1f s", tag.c_str(),
                 result.val_mse, result.val_mse_of_mean, secondsSince(t1)));
    }
  }
  return {model, cardValMse(model)};
}

}  // namespace scout::paper
