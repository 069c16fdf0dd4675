// Training scout's H3 network with libtorch (see train.hpp).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>

#include "network.hpp"
#include "scout/core/error.hpp"
#include "scout/core/random.hpp"
#include "scout/learn/train.hpp"

namespace scout::learn {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;
using Clock = std::chrono::steady_clock;

namespace {

void shuffle(std::vector<std::size_t>& v, Rng& rng) {
  for (std::size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[rng.index(i)]);
}

// Unpacks the states of `rows` into a [B, 2, 50, 50] tensor.
torch::Tensor batchInput(const Dataset& data, std::span<const std::size_t> rows,
                         std::vector<float>& buffer) {
  buffer.resize(rows.size() * kStateValues);
  for (std::size_t b = 0; b < rows.size(); ++b) {
    unpackState(std::span<const std::uint8_t>(data.states.data() + rows[b] * kPackedStateBytes,
                                              kPackedStateBytes),
                std::span<float>(buffer.data() + b * kStateValues, kStateValues));
  }
  return torch::from_blob(
      buffer.data(),
      {static_cast<std::int64_t>(rows.size()), kStateChannels, kStateSide, kStateSide},
      torch::kFloat32);
}

torch::Tensor batchLabels(const Dataset& data, std::span<const std::size_t> rows) {
  std::vector<float> y(rows.size());
  for (std::size_t b = 0; b < rows.size(); ++b) y[b] = data.labels[rows[b]];
  return torch::tensor(y);
}

// MSE in label units over `rows`, batched, without gradients.
double evaluate(Net& net, const Dataset& data, const std::vector<std::size_t>& rows,
                std::vector<float>& buffer) {
  if (rows.empty()) return 0;
  const c10::InferenceMode guard;
  net->eval();
  double sum = 0;
  constexpr std::size_t kChunk = 1024;
  for (std::size_t at = 0; at < rows.size(); at += kChunk) {
    const std::span<const std::size_t> chunk(rows.data() + at, std::min(kChunk, rows.size() - at));
    const torch::Tensor y = net->forward(batchInput(data, chunk, buffer));
    sum += (y - batchLabels(data, chunk)).pow(2).sum().item<double>();
  }
  return sum / static_cast<double>(rows.size());
}

std::string utcNow() {
  const std::time_t t = std::time(nullptr);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return text;
}

}  // namespace

TrainResult trainModel(const Dataset& data, const fs::path& dataset_dir, const TrainParams& params,
                       const fs::path& out,
                       const std::function<void(const EpochReport&)>& on_epoch) {
  params.validate();
  const auto t0 = Clock::now();
  torch::set_num_threads(params.threads);
  torch::manual_seed(params.seed);
  Rng rng(deriveSeed(params.seed, 0x53504c54));  // "SPLT"

  // Validation split by map: a seeded shuffle of the map ids, the first
  // ceil(fraction * maps) of them held out.
  std::vector<std::int32_t> maps(
      std::set<std::int32_t>(data.map_ids.begin(), data.map_ids.end()).size());
  {
    const std::set<std::int32_t> unique(data.map_ids.begin(), data.map_ids.end());
    maps.assign(unique.begin(), unique.end());
  }
  if (maps.size() < 2) {
    throw ParameterError("dataset maps", std::to_string(maps.size()),
                         "at least 2 (the validation split is by map)");
  }
  std::vector<std::size_t> order(maps.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  shuffle(order, rng);
  const auto held = std::clamp<std::size_t>(
      static_cast<std::size_t>(std::ceil(params.val_fraction * static_cast<double>(maps.size()))),
      1, maps.size() - 1);
  std::set<std::int32_t> val_maps;
  for (std::size_t i = 0; i < held; ++i) val_maps.insert(maps[order[i]]);
  std::vector<std::size_t> train_rows;
  std::vector<std::size_t> val_rows;
  for (std::size_t i = 0; i < data.size(); ++i) {
    (val_maps.count(data.map_ids[i]) ? val_rows : train_rows).push_back(i);
  }
  if (params.max_samples != 0 && train_rows.size() > params.max_samples) {
    shuffle(train_rows, rng);
    train_rows.resize(params.max_samples);
    std::sort(train_rows.begin(), train_rows.end());
  }
  if (train_rows.empty() || val_rows.empty()) {
    throw ParameterError("dataset samples", std::to_string(data.size()),
                         "samples on both sides of the map split");
  }

  double mean = 0;
  for (const std::size_t r : train_rows) mean += data.labels[r];
  mean /= static_cast<double>(train_rows.size());
  double var = 0;
  for (const std::size_t r : train_rows) var += (data.labels[r] - mean) * (data.labels[r] - mean);
  var /= static_cast<double>(train_rows.size());
  const double std = var > 1e-12 ? std::sqrt(var) : 1.0;
  double val_mean_mse = 0;
  for (const std::size_t r : val_rows)
    val_mean_mse += (data.labels[r] - mean) * (data.labels[r] - mean);
  val_mean_mse /= static_cast<double>(val_rows.size());

  Net net(params.arch);
  net->setLabelScale(static_cast<float>(mean), static_cast<float>(std));
  torch::optim::Adam optimizer(net->parameters(), torch::optim::AdamOptions(params.learning_rate));
  std::size_t parameter_count = 0;
  for (const torch::Tensor& p : net->parameters())
    parameter_count += static_cast<std::size_t>(p.numel());

  TrainResult result;
  result.train_samples = train_rows.size();
  result.val_samples = val_rows.size();
  result.train_maps = maps.size() - held;
  result.val_maps = held;
  result.val_mse_of_mean = val_mean_mse;
  result.parameters = parameter_count;
  double best = std::numeric_limits<double>::infinity();
  double best_train = 0;
  std::vector<torch::Tensor> best_weights;
  int since_best = 0;
  std::vector<float> buffer;
  Json epochs = Json::array();
  const auto batch = static_cast<std::size_t>(params.batch);
  for (int epoch = 1; epoch <= params.epochs; ++epoch) {
    const auto te = Clock::now();
    Rng epoch_rng(deriveSeed(params.seed, static_cast<std::uint64_t>(epoch)));
    std::vector<std::size_t> rows = train_rows;
    shuffle(rows, epoch_rng);
    net->train();
    double loss_sum = 0;
    for (std::size_t at = 0; at < rows.size(); at += batch) {
      const std::span<const std::size_t> chunk(rows.data() + at, std::min(batch, rows.size() - at));
      const torch::Tensor x = batchInput(data, chunk, buffer);
      const torch::Tensor target = (batchLabels(data, chunk) - mean) / std;
      optimizer.zero_grad();
      const torch::Tensor loss = torch::mse_loss(net->raw(x), target);
      loss.backward();
      optimizer.step();
      loss_sum += loss.item<double>() * static_cast<double>(chunk.size());
    }
    EpochReport report;
    report.epoch = epoch;
    report.train_mse = loss_sum / static_cast<double>(rows.size()) * std * std;
    report.val_mse = evaluate(net, data, val_rows, buffer);
    report.best = report.val_mse < best;
    report.seconds = std::chrono::duration<double>(Clock::now() - te).count();
    epochs.push_back({{"epoch", epoch},
                      {"train_mse", report.train_mse},
                      {"val_mse", report.val_mse},
                      {"seconds", report.seconds}});
    result.epochs_run = epoch;
    if (report.best) {
      best = report.val_mse;
      best_train = report.train_mse;
      result.best_epoch = epoch;
      best_weights.clear();
      for (const torch::Tensor& p : net->parameters()) best_weights.push_back(p.detach().clone());
      since_best = 0;
    } else {
      ++since_best;
    }
    if (on_epoch) on_epoch(report);
    if (since_best >= params.patience) break;
  }
  {
    torch::NoGradGuard no_grad;
    auto current = net->parameters();
    for (std::size_t i = 0; i < current.size(); ++i) current[i].copy_(best_weights[i]);
  }
  result.val_mse = best;
  result.train_mse = best_train;
  result.seconds = std::chrono::duration<double>(Clock::now() - t0).count();

  if (!out.parent_path().empty()) fs::create_directories(out.parent_path());
  torch::save(net, out.string());
  Json card;
  card["format"] = kScoutCnnFormat;
  card["format_version"] = 1;
  card["d"] = data.d;
  card["T"] = data.horizon;
  card["objective"] = data.objective;
  card["input"] = {{"shape", {kStateChannels, kStateSide, kStateSide}},
                   {"channels", {"temp_mask (1 = explored)", "map (1 = known occupied)"}},
                   {"out_of_grid", "explored and occupied"},
                   {"resize", kResizeMethod}};
  card["output"] = "H3, the predicted V_T, in label units [cells for objective gain]";
  card["architecture"] = {{"name", params.arch.name},
                          {"layers", architectureText(params.arch.name)},
                          {"channels", params.arch.channels},
                          {"hidden", params.arch.hidden},
                          {"parameters", parameter_count}};
  card["label_mean"] = mean;
  card["label_std"] = std;
  card["data"] = {{"dir", dataset_dir.string()},
                  {"card_hash", data.card_hash},
                  {"samples", data.size()},
                  {"train_samples", result.train_samples},
                  {"val_samples", result.val_samples},
                  {"train_maps", result.train_maps},
                  {"val_maps", result.val_maps},
                  {"val_map_ids", val_maps}};
  card["training"] = {{"loss", "MSE on labels normalised by the training mean and std"},
                      {"optimizer", "Adam"},
                      {"learning_rate", params.learning_rate},
                      {"batch", params.batch},
                      {"max_epochs", params.epochs},
                      {"patience", params.patience},
                      {"val_fraction", params.val_fraction},
                      {"split", "by map: seeded shuffle of the map ids"},
                      {"max_samples", params.max_samples},
                      {"seed", params.seed},
                      {"threads", params.threads},
                      {"epochs_run", result.epochs_run},
                      {"best_epoch", result.best_epoch},
                      {"epochs", epochs}};
  card["metrics"] = {{"train_mse", result.train_mse},
                     {"val_mse", result.val_mse},
                     {"val_mse_predicting_train_mean", result.val_mse_of_mean}};
  card["time_seconds"] = result.seconds;
  card["created"] = utcNow();
  card["libtorch"] = TORCH_VERSION;
  std::ofstream(modelCardPath(out)) << card.dump(1) << '\n';
  return result;
}

}  // namespace scout::learn
