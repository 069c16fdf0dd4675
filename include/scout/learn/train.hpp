#pragma once
/// Training the H3 CNN on a dataset (dataset.hpp) with libtorch: MSE and Adam
/// on labels normalised by the training split's mean and std, a validation
/// split by map, early stopping on the validation MSE. Writes the model and
/// its card (model.hpp).
///
/// Determinism: on CPU, the same dataset, parameters, seed and thread count
/// give the same model bit for bit (torch::manual_seed for the initial
/// weights, scout's Rng for the split and the shuffles, a fixed thread count).

#include <cstdint>
#include <filesystem>
#include <functional>

#include "scout/learn/dataset.hpp"
#include "scout/learn/model.hpp"

namespace scout::learn {

struct TrainParams {
  NetworkArch arch;
  int epochs = 20;   ///< at most, 1 .. 10000
  int patience = 3;  ///< epochs without a better validation MSE before stopping, 1 .. 10000
  int batch = 128;   ///< samples per step, 1 .. 65536
  double learning_rate = 2e-3;  ///< Adam step size, (0, 1]
  double val_fraction = 0.15;   ///< share of the maps held out, (0, 0.9]
  std::uint64_t seed = 1;
  int threads = 1;  ///< libtorch intra-op threads, 1 .. 256
  /// Use at most this many training samples (a seeded choice); 0 = all.
  std::size_t max_samples = 0;
  void validate() const;
};

struct EpochReport {
  int epoch = 0;  ///< 1-based
  double train_mse = 0;
  double val_mse = 0;
  double seconds = 0;  ///< this epoch [s]
  bool best = false;   ///< best validation MSE so far (the weights kept)
};

struct TrainResult {
  int epochs_run = 0;
  int best_epoch = 0;
  double train_mse = 0;  ///< of the kept weights, label units squared
  double val_mse = 0;
  double val_mse_of_mean = 0;  ///< validation MSE of predicting the training mean
  std::size_t train_samples = 0;
  std::size_t val_samples = 0;
  std::size_t train_maps = 0;
  std::size_t val_maps = 0;
  std::size_t parameters = 0;
  double seconds = 0;
};

/// Trains, writes `out` and modelCardPath(out). `dataset_dir` is recorded in
/// the card. Throws ParameterError for bad parameters or a dataset with fewer
/// than two maps.
TrainResult trainModel(const Dataset& data, const std::filesystem::path& dataset_dir,
                       const TrainParams& params, const std::filesystem::path& out,
                       const std::function<void(const EpochReport&)>& on_epoch = {});

}  // namespace scout::learn
