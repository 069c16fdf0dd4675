#pragma once
/// The paper's learned (H3) experiments as experiment configs, their published
/// numbers (SPEC.md, "The paper's experiments") and side-by-side tables:
/// the gamma = 1 column of the parameter table, the state size d, the
/// look-ahead T, the H4 weight delta and the map sizes. Each config is what
/// the matching configs/paper_*.toml says (tests compare their job lists).

#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "scout/experiment/config.hpp"
#include "scout/experiment/paper.hpp"
#include "scout/experiment/report.hpp"

namespace scout::experiment {

/// Gamma = 1 column of the parameter table (the paper used d = 20 there).
inline constexpr std::array<PaperParamsRow, 7> kPaperParamsGamma1{{{3, 1, 1086, 15850},
                                                                   {1, 1, 934, 9127},
                                                                   {1, 5, 730, 5070},
                                                                   {1, 10, 684, 4728},
                                                                   {1, 12, 675, 4798},
                                                                   {1, 15, 682, 4255},
                                                                   {1, 20, 680, 4630}}};
/// A swept value and the paper's mean steps (and, for T, validation MSE).
struct PaperSweepPoint {
  int value;
  double mu;   ///< [steps]
  double mse;  ///< the paper's validation MSE; NaN where it gives none
};
inline constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();
/// 1:12:1, T = 1.
inline constexpr std::array<PaperSweepPoint, 3> kPaperStateSizes{
    {{20, 675, kNoValue}, {30, 669, kNoValue}, {40, 667, kNoValue}}};
/// 1:12:1, d = 40.
inline constexpr std::array<PaperSweepPoint, 3> kPaperHorizons{
    {{1, 667, 2.62}, {2, 677, 8.1}, {3, 693, 40.26}}};
/// 1:12:1:delta, d = 40, T = 1.
inline constexpr std::array<PaperSweepPoint, 5> kPaperDeltas{{{10, 659, kNoValue},
                                                              {15, 650, kNoValue},
                                                              {20, 645, kNoValue},
                                                              {25, 651, kNoValue},
                                                              {30, 649, kNoValue}}};
/// S [%] against cost-utility 1:15 for side L: H3 (1:12:1) and H3 + H4 (1:12:1:20).
struct PaperMapSizePoint {
  int side;
  double s_h3;
  double s_h3_h4;
};
inline constexpr std::array<PaperMapSizePoint, 4> kPaperMapSizes{
    {{50, 3.6, 6.5}, {75, 4.0, 6.2}, {100, 3.4, 7.1}, {150, 2.5, 6.7}}};
/// Base seed of the map-size evaluation maps (configs/paper_map_sizes.toml).
inline constexpr std::uint64_t kMapSizesEvaluationSeed = 20240502;

/// A model for one value of a sweep (d or T).
struct SweepModel {
  int value = 0;
  std::filesystem::path path;
};

/// gamma = 1 column: per row of the table the cost-utility planner "A:B"
/// (gamma 0, as in `scout reproduce params`) and "A:B:1" (the paper planner,
/// gamma 1, no H4, the model) with "A:B" as its baseline.
ExperimentConfig gammaOneConfig(const ParamsExperiment& maps, const std::filesystem::path& model);
/// State size: "1:12" (gamma 0) and "d20", "d30", ... (1:12:1 with that model).
ExperimentConfig stateSizeConfig(const ParamsExperiment& maps,
                                 const std::vector<SweepModel>& models);
/// Look-ahead: "1:12" and "T1", "T2", ... (1:12:1 with that model).
ExperimentConfig horizonConfig(const ParamsExperiment& maps, const std::vector<SweepModel>& models);
/// H4 weight: "1:12", "1:12:1" (delta 0) and "delta10" .. "delta30" (1:12:1:delta).
ExperimentConfig deltaConfig(const ParamsExperiment& maps, const std::filesystem::path& model);

struct MapSizesExperiment {
  std::vector<int> sides{50, 75, 100, 150};
  int maps = 20;  ///< per side
  int episodes = 10;
  std::uint64_t base_seed = kMapSizesEvaluationSeed;
  StartPolicy start = StartPolicy::PerMap;
  RandomRectanglesParams generator;
  std::string map_set = "sizes";
};
/// Map sizes: "baseline-1:15" (cost-utility), "h3-1:12:1" and "h3h4-1:12:1:20",
/// both against the baseline.
ExperimentConfig mapSizesConfig(const MapSizesExperiment& experiment,
                                const std::filesystem::path& model);

/// One row of a side-by-side table of a learned experiment.
struct LearnedRow {
  std::string setting;  ///< what the row varies, e.g. "d = 20"
  std::string planner;  ///< its label in the results
  std::string group = "50x50";
  double paper_mu = kNoValue;     ///< [steps]
  double paper_sigma = kNoValue;  ///< [steps^2]
  double paper_s = kNoValue;      ///< [%] S against the row's baseline
  double mse = kNoValue;          ///< validation MSE of the row's model (its card)
  double paper_mse = kNoValue;
};
/// Markdown table: ours next to the paper's with relative differences, S with
/// its interval, the MSE columns when any row has one. Throws Error when the
/// report lacks a row.
std::string learnedTable(const Report& report, const std::string& map_set,
                         const std::vector<LearnedRow>& rows);

}  // namespace scout::experiment
