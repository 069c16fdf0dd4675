#pragma once
/// How far from optimal: the shortest walk on the true map whose scans meet an
/// episode's end rule, bracketed between a lower bound and a feasible walk, and
/// solved exactly on small maps. docs/optimum.md gives the problem and the proofs.

#include <cstdint>
#include <optional>

#include "scout/optimum/coverage_problem.hpp"
#include "scout/optimum/exact_search.hpp"
#include "scout/optimum/lower_bound.hpp"
#include "scout/optimum/upper_bound.hpp"

namespace scout::optimum {

/// The world of the episode the optimum is for, and how hard to work on it.
struct OptimumParams {
  SensorModel sensor;                              ///< the episode's sensor
  Connectivity connectivity = Connectivity::Four;  ///< the episode's motion
  std::int64_t done_unexplored = 0;                ///< the episode's end rule [cells], 0 .. 2^40
  UpperBoundParams upper;
  LowerBoundParams lower;
  bool exact = false;  ///< also run the exact search
  ExactParams exact_params;
  /// Throws ParameterError naming the parameter and its range.
  void validate() const;
};

/// The bracket LB <= OPT <= UB.
struct OptimumResult {
  bool feasible = false;      ///< some walk meets the end rule
  std::size_t coverable = 0;  ///< |C| [cells]
  std::size_t reachable = 0;  ///< |R| [cells]
  LowerBound lower;
  UpperBound upper;
  std::optional<ExactResult> exact;  ///< with OptimumParams::exact
  /// (UB - LB) / UB; 0 when UB = 0.
  [[nodiscard]] double gap() const noexcept {
    return upper.steps == 0
               ? 0.0
               : static_cast<double>(upper.steps - lower.steps) / static_cast<double>(upper.steps);
  }
  double problem_time_s = 0;  ///< building the scans [s]
  double time_s = 0;          ///< everything [s]
};

/// Brackets the optimum from `start` on `truth`. Throws ParameterError for bad
/// parameters or a start that is not a free cell.
OptimumResult solveOptimum(const OccupancyGrid& truth, Cell start, const OptimumParams& params);

}  // namespace scout::optimum
