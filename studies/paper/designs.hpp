#pragma once
/// The paper's experiments as the configs/paper_*.toml files define them, read
/// at run time from the shipped files (core/data_dir.hpp) with the changes a
/// `scout reproduce` target asks for applied to the loaded config: fewer maps
/// or episodes (--quick, --maps, --episodes), another seed or start policy,
/// other model files. Each design is written down once, in its TOML file.

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "scout/experiment/config.hpp"

namespace scout::paper {

/// The paper's experiments, one configs/paper_*.toml each.
enum class PaperDesign : std::uint8_t {
  Params,     ///< paper_params.toml: parameter variation, gamma = 0
  GammaOne,   ///< paper_gamma1.toml: the gamma = 1 column beside gamma = 0
  StateSize,  ///< paper_state_size.toml: d = 20 / 30 / 40
  Horizon,    ///< paper_horizon.toml: T = 1 / 2 / 3
  Delta,      ///< paper_delta.toml: the H4 weight delta
  MapSizes,   ///< paper_map_sizes.toml: L = 50 .. 150, H3 and H3 + H4
};

/// "configs/paper_params.toml", ... (relative to the shipped files).
std::string designFileName(PaperDesign design);
/// The shipped file of a design, or designFileName() relative to the current
/// folder when no shipped files are found.
std::filesystem::path designFile(PaperDesign design);

/// What a reproduce target changes in a design. Zero / empty keeps the file's.
struct DesignOverrides {
  int maps = 0;                            ///< maps per size of every map set, 0 .. 100000
  int episodes = 0;                        ///< episodes per map, 0 .. 100000
  std::optional<std::uint64_t> base_seed;  ///< of every map set
  std::optional<experiment::StartPolicy> start;
  /// The H3 model of every planner that has one.
  std::filesystem::path model;
  /// Per planner label, its model (the sweeps' models, built under a cache
  /// folder); wins over `model`.
  std::map<std::string, std::filesystem::path> planner_models;
  void validate() const;
  /// Whether anything is overridden.
  [[nodiscard]] bool any() const noexcept;
};

/// The design read from `toml` with `overrides` applied: model files are put
/// in place before the config is checked (so a sweep's file may name models
/// that only exist under another folder), counts and seeds after. The result
/// keeps the file's text when nothing is overridden, else its source text is
/// the changed config (configToToml). Models are checked with
/// experiment::learnModelFiles(). Throws ParseError, ParameterError.
experiment::ExperimentConfig loadDesign(const std::filesystem::path& toml,
                                        const DesignOverrides& overrides = {});
/// loadDesign(designFile(design), overrides).
experiment::ExperimentConfig loadDesign(PaperDesign design, const DesignOverrides& overrides = {});

}  // namespace scout::paper
