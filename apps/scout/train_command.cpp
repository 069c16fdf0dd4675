// `scout train`: the H3 CNN from a dataset folder, with a line per epoch and a
// model card beside the model.
#include <cstdio>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "scout/core/error.hpp"
#include "scout/learn/train.hpp"

namespace scout::cli {
namespace {

struct TrainOptions {
  std::string data;
  std::string out;
  learn::TrainParams params;
  std::vector<int> channels;  // empty: the layout's default
  bool quiet = false;
};

void run(TrainOptions& o) {
  o.params.arch.channels =
      o.channels.empty() ? learn::NetworkArch::defaultChannels(o.params.arch.name) : o.channels;
  o.params.validate();
  const learn::Dataset data = learn::loadDataset(o.data);
  if (!o.quiet) {
    std::cout << "train: " << data.size() << " samples, d = " << data.d << ", T = " << data.horizon
              << " (" << data.objective << "), dataset card " << data.card_hash << '\n';
  }
  const auto on_epoch = [&o](const learn::EpochReport& e) {
    if (o.quiet) return;
    std::printf("epoch %3d  train MSE %9.4f  val MSE %9.4f  %6.1f s%s\n", e.epoch, e.train_mse,
                e.val_mse, e.seconds, e.best ? "  *" : "");
    std::fflush(stdout);
  };
  const learn::TrainResult r = learn::trainModel(data, o.data, o.params, o.out, on_epoch);
  if (!o.quiet) {
    std::cout << "train: best epoch " << r.best_epoch << " of " << r.epochs_run << ": val MSE "
              << r.val_mse << " (predicting the mean: " << r.val_mse_of_mean << "), train MSE "
              << r.train_mse << "; " << r.train_samples << " train / " << r.val_samples
              << " val samples from " << r.train_maps << " / " << r.val_maps << " maps; "
              << r.parameters << " parameters; " << r.seconds << " s\n"
              << "train: wrote " << o.out << " and " << learn::modelCardPath(o.out).string()
              << '\n';
  }
}

}  // namespace

void addTrainCommand(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<TrainOptions>();
  learn::TrainParams& p = o->params;
  CLI::App* cmd = app.add_subcommand("train", "Train the H3 CNN on a dataset from `scout dataset`");
  cmd->add_option("--data", o->data, "Dataset folder")->required()->check(CLI::ExistingDirectory);
  cmd->add_option("--out", o->out, "Model file (its card is written beside it)")->required();
  cmd->add_option("--epochs", p.epochs, "Epochs at most")->capture_default_str();
  cmd->add_option("--patience", p.patience, "Stop after this many epochs without improvement")
      ->capture_default_str();
  cmd->add_option("--batch", p.batch, "Batch size")->capture_default_str();
  cmd->add_option("--lr", p.learning_rate, "Adam learning rate")->capture_default_str();
  cmd->add_option("--val-fraction", p.val_fraction, "Share of maps held out for validation")
      ->capture_default_str();
  cmd->add_option("--seed", p.seed, "Seed (initial weights, split, shuffles)")
      ->capture_default_str();
  cmd->add_option("--threads", p.threads, "libtorch threads (results depend on it)")
      ->capture_default_str();
  cmd->add_option("--max-samples", p.max_samples, "Use at most this many training samples (0: all)")
      ->capture_default_str();
  cmd->add_option("--arch", p.arch.name,
                  "Network layout: scout-cnn-v2 (pooled, fast) or scout-cnn-v1 (strided)")
      ->capture_default_str();
  cmd->add_option("--channels", o->channels,
                  "Channels per convolution (v2: 1 number, default 8; v1: 3, default 8 16 16)")
      ->expected(1, 3);
  cmd->add_option("--hidden", p.arch.hidden, "Width of the hidden layer")->capture_default_str();
  cmd->add_flag("-q,--quiet", o->quiet, "No progress lines");
  cmd->callback([o, &exit_code] {
    run(*o);
    exit_code = 0;
  });
}

}  // namespace scout::cli
