#pragma once
/// The upper bound: a feasible walk. Viewpoints are chosen greedily (the most
/// new cells of C per step of the way there), the walk through them is improved
/// by local search (dropping viewpoints, 2-opt, or-opt), and the result is
/// replayed through the episode's own scan before it is reported.

#include <cstdint>
#include <vector>

#include "scout/optimum/coverage_problem.hpp"

namespace scout::optimum {

struct UpperBoundParams {
  /// Greedy scores gain / distance^a, one restart per exponent a (each 0 .. 8).
  std::vector<double> exponents{0.5, 1.0, 1.5, 2.0, 3.0};
  /// Time for the local search over all restarts [s], > 0 .. 86400.
  double time_limit_s = 30;
  /// Local-search rounds per restart, 0 .. 10000 (0: the greedy walk as it is).
  int max_rounds = 100;
  /// Perturbations per restart after the local search converges, 0 .. 10^7:
  /// a few consecutive viewpoints dropped, the walk completed greedily and
  /// searched again, kept when shorter (iterated local search).
  int perturbations = 300;
  std::uint64_t seed = 1;  ///< seeds the perturbations
  /// Throws ParameterError naming the parameter and its range.
  void validate() const;
  friend bool operator==(const UpperBoundParams&, const UpperBoundParams&) = default;
};

enum class BoundStatus : std::uint8_t {
  Found,       ///< a bound was computed
  Infeasible,  ///< no walk can meet the end rule (a cell of C no scan sees)
};
const char* toString(BoundStatus status) noexcept;

/// A feasible walk and how it was found.
struct UpperBound {
  BoundStatus status = BoundStatus::Infeasible;
  std::vector<Cell> walk;         ///< walk[0] = start; steps = walk.size() - 1
  std::int64_t steps = 0;         ///< [steps]
  double travel = 0;              ///< travel distance [cells] (sqrt(2) per diagonal step)
  std::size_t viewpoints = 0;     ///< viewpoints the walk visits in order
  std::int64_t greedy_steps = 0;  ///< the best greedy walk before local search [steps]
  double best_exponent = 0;       ///< the restart that gave the walk
  std::int64_t fixes = 0;         ///< viewpoints appended after the replay (0 when consistent)
  double time_s = 0;              ///< [s]
};

/// Computes the walk; it is replayed with replayWalk and extended greedily
/// until the replay meets the end rule. Throws ParameterError for bad params.
UpperBound upperBound(const CoverageProblem& problem, const UpperBoundParams& params = {});

}  // namespace scout::optimum
