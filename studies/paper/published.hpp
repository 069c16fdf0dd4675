#pragma once
/// The paper's published numbers (SPEC.md, "The paper's experiments") and the
/// seeds its reproduction uses. Nothing here runs anything: the designs are
/// configs/paper_*.toml (paper/designs.hpp), the tables paper/comparison.hpp.

#include <array>
#include <cstdint>
#include <limits>
#include <string>

namespace scout::paper {

/// "No number": the paper gives none, or a run has none.
inline constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();

/// A row of the paper's "parameter variation" table.
struct PaperParamsRow {
  double alpha;
  double beta;
  double mu;     ///< [steps]
  double sigma;  ///< [steps^2]
};
/// Gamma = 0 column of the parameter table.
inline constexpr std::array<PaperParamsRow, 7> kPaperParamsGamma0{{{3, 1, 1076, 17565},
                                                                   {1, 1, 917, 9832},
                                                                   {1, 5, 723, 4945},
                                                                   {1, 10, 699, 4266},
                                                                   {1, 12, 691, 5080},
                                                                   {1, 15, 690, 4917},
                                                                   {1, 20, 691, 4500}}};
/// Gamma = 1 column of the parameter table (the paper used d = 20 there).
inline constexpr std::array<PaperParamsRow, 7> kPaperParamsGamma1{{{3, 1, 1086, 15850},
                                                                   {1, 1, 934, 9127},
                                                                   {1, 5, 730, 5070},
                                                                   {1, 10, 684, 4728},
                                                                   {1, 12, 675, 4798},
                                                                   {1, 15, 682, 4255},
                                                                   {1, 20, 680, 4630}}};
/// The row of 1:12 (gamma 0), every learned sweep's baseline.
inline constexpr std::size_t kPaperRow1To12 = 4;

/// The tolerances the project's defaults are calibrated to (relative).
inline constexpr double kMuTolerance = 0.05;
inline constexpr double kSigmaTolerance = 0.30;

/// A swept value and the paper's mean steps (and, for T, validation MSE).
struct PaperSweepPoint {
  int value;
  double mu;   ///< [steps]
  double mse;  ///< the paper's validation MSE; NaN where it gives none
};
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
  int side;  ///< [cells]
  double s_h3;
  double s_h3_h4;
};
inline constexpr std::array<PaperMapSizePoint, 4> kPaperMapSizes{
    {{50, 3.6, 6.5}, {75, 4.0, 6.2}, {100, 3.4, 7.1}, {150, 2.5, 6.7}}};

/// Published S [%] of the paper's full planner (H3 + H4, 1:12:1:20) against
/// cost-utility 1:15 on its random maps of side `side` [cells]; NaN for a side
/// the paper did not run.
double paperPublishedS(int side);

/// Base seed of the evaluation maps of configs/paper_params.toml (and of every
/// design on its maps).
inline constexpr std::uint64_t kParamsEvaluationSeed = 20240501;
/// Base seed of the calibration maps (never the evaluation seed).
inline constexpr std::uint64_t kCalibrationSeed = 77001;
/// Base seed of the map-size evaluation maps (configs/paper_map_sizes.toml).
inline constexpr std::uint64_t kMapSizesEvaluationSeed = 20240502;

/// Planner label of a weight ratio: "3:1", "1:12", ...
std::string weightLabel(double alpha, double beta);

}  // namespace scout::paper
