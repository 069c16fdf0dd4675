#pragma once
/// A training distribution as data: one TOML design, one cost-to-go dataset
/// (learn/dataset.hpp) per row, each row a map family, a sensor, a motion
/// model, an end rule, the recording planner and the rollout base. `scout
/// dataset --design FILE --out DIR` generates row r into DIR/<r's name>/;
/// configs/generalize_train.toml is the shipped design.
///
/// Format. Top-level keys, every row's defaults: name, episodes (per map, 1),
/// every (2), planner ("cost-utility"), alpha, beta, N, k (the planner's
/// own), with_nearest (false), rollout_base ("nearest"), rollout_horizon (0),
/// rollout_seeds (1), rollout_terminal ("own-rate" or "decision-rate",
/// rollout.hpp). Then [[rows]], each with
///   - name (the folder; letters, digits and _ . : + -) and base_seed;
///   - a map family with the keys of an experiment's [[map_sets]]: generator
///     with its parameters, one size (size = L or sizes = [[W, H]]) and
///     count; or folder (relative to the design) with split ("train" or
///     "dev"), count (the first files by name), offset (after the first N),
///     image_rule, downsample;
///   - the world with the keys of an experiment's [world]: sensor, radius,
///     occlusion, range, fov, beams, range_noise, noise_seed, connectivity,
///     done_unexplored (the end rule; replan and max_steps are not keys here);
///   - optionally any default key above, for this row only.
/// Every map of a row starts where its file marks the start, else at the
/// start-cell rule's cell (learn/dataset.hpp has the seeds).
///
/// Errors are ParseError "FILE:LINE: KEY: ..." (the experiment config's
/// reader). The protocol (configs/README.md, seed ranges) is kept at parse
/// time: split = "eval", a file of the evaluation split, two rows with one
/// name or one base seed, and each base seed `check_seed` refuses (the CLI
/// passes its check of the evaluation and development seeds) are errors.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "scout/learn/dataset.hpp"

namespace scout::experiment {

struct DatasetDesignRow {
  std::string name;  ///< the row's folder under the design's output folder
  /// The row's dataset (label cost-to-go); jobs and shard are set by
  /// generateDesign.
  learn::DatasetParams params;
};

struct DatasetDesign {
  std::string name;
  std::string source_name;  ///< the file it was read from
  std::string source_text;  ///< its text, written beside the datasets
  std::vector<DatasetDesignRow> rows;
};

/// Throws ParameterError for a base seed that must not be used for training.
using BaseSeedCheck = std::function<void(std::uint64_t base_seed)>;

/// Parses a design; relative folders are relative to `base_dir`. Throws
/// ParseError naming `source_name`, the line and the key.
DatasetDesign parseDatasetDesign(const std::string& text, const std::string& source_name,
                                 const std::filesystem::path& base_dir,
                                 const BaseSeedCheck& check_seed = {});
/// Reads and parses the design file at `path` (folders relative to its folder).
DatasetDesign loadDatasetDesign(const std::filesystem::path& path,
                                const BaseSeedCheck& check_seed = {});

/// The design with each row cut to its first map (`--quick`: a smoke test).
DatasetDesign quickDesign(DatasetDesign design);

struct DesignRowSummary {
  std::string name;
  learn::DatasetSummary summary;
};

/// Progress: the row, then as learn::DatasetProgress within the row.
using DesignProgress =
    std::function<void(const std::string& row, const learn::DatasetMapReport& map, std::size_t done,
                       std::size_t total)>;

/// Generates (or resumes) every row, in order, into out / row name, with
/// `jobs` maps of a row in parallel; with shard I of K only the maps j of each
/// row with j % K == I - 1, leaving the rows unfinished (a run without a
/// shard into the same folder then finishes them, or `scout dataset-merge`
/// per row). Writes the design's text to out / design.toml. Throws as
/// learn::generateDataset.
std::vector<DesignRowSummary> generateDesign(const DatasetDesign& design,
                                             const std::filesystem::path& out, int jobs,
                                             int shard_index = 1, int shard_count = 1,
                                             const DesignProgress& progress = {});

}  // namespace scout::experiment
