#pragma once
/// The H3 models the paper's sweeps need (state size d, look-ahead T) and how
/// `scout reproduce` makes them: a recipe per model (the dataset of `scout
/// dataset` and the training of `scout train`), a cache folder where datasets
/// resume and current models are reused, and the model card's verdict on
/// whether a cached model is current.

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>

#include "studies/paper/published.hpp"

namespace scout::paper {

/// How one H3 model of a sweep is made.
struct ModelRecipe {
  int d = 40;       ///< state size [cells]
  int horizon = 1;  ///< oracle look-ahead T
  int maps = 240;   ///< training maps (base seed learn::kTrainingBaseSeed)
  int every = 2;    ///< record every n-th decision
  int epochs = 12;
  int patience = 3;
  std::size_t max_samples = 150000;  ///< 0 = all
  /// "d40_T1": the file names under the cache folder.
  [[nodiscard]] std::string tag() const;
};

/// The recipe of models/h3_d40_T1.pt (scripts/make_model.sh) with another d.
/// Every d is trained, d = 40 included: the shipped model's card may come from
/// maps of older generator defaults, and a sweep must differ only in d.
ModelRecipe shippedRecipe(int d);
/// Quick models: a tiny dataset (8 maps, about 4000 labels; 15 s at T = 3)
/// and four epochs, enough to exercise the pipeline, not to learn H3 well.
ModelRecipe quickRecipe(int d, int horizon);
/// The look-ahead sweep's datasets: the oracle at T = 3 labels about 157
/// candidates per second, so every T gets the same smaller design (60 maps,
/// every 4th decision, about 35 000 labels, a few minutes at T = 3).
ModelRecipe horizonRecipe(int horizon);

/// The validation MSE in a model's card, NaN when the card or the number is missing.
double cardValMse(const std::filesystem::path& model);
/// Whether the model's card names the dataset of `data_card_hash` and today's
/// default network layout (a model from before a layout change is stale).
bool modelIsCurrent(const std::filesystem::path& model, const std::string& data_card_hash);

struct BuiltModel {
  std::filesystem::path path;
  double val_mse = kNoValue;  ///< from its card
};
/// Progress lines ("dataset d40_T1: map 3/8, ..."); empty = quiet.
using ModelLog = std::function<void(const std::string& line)>;
/// Builds (or reuses) the dataset and the model of a recipe under `dir`:
/// data_TAG/ resumes where it stopped, and h3_TAG.pt is kept when
/// modelIsCurrent() (else trained again). `jobs`: dataset threads.
BuiltModel ensureModel(const std::filesystem::path& dir, const ModelRecipe& recipe, int jobs,
                       const ModelLog& log = {});

}  // namespace scout::paper
