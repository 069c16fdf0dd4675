#pragma once
/// The lower bound: the largest of four bounds that no walk can beat
/// (docs/optimum.md proves each): the farthest cell of C, the area a step can
/// newly explore, a spanning tree over the seeing regions of witness cells, and
/// the LP relaxation (lp_bound.hpp).

#include <cstddef>
#include <cstdint>

#include "scout/optimum/coverage_problem.hpp"
#include "scout/optimum/lp_bound.hpp"

namespace scout::optimum {

struct LowerBoundParams {
  bool lp = true;  ///< solve the LP relaxation (GLPK)
  LpBoundParams lp_params;
  /// Witness cells for the spanning-tree bound, 0 .. 100000 (0: no tree bound).
  std::int64_t max_witnesses = 2000;
  void validate() const;
  friend bool operator==(const LowerBoundParams&, const LowerBoundParams&) = default;
};

struct LowerBound {
  std::int64_t steps = 0;        ///< the bound: the largest of the four [steps]
  std::int64_t farthest = 0;     ///< steps to the farthest seeing region [steps]
  std::int64_t area = 0;         ///< cells to explore / most new cells one step explores
  std::int64_t region_tree = 0;  ///< spanning tree over witness regions and the start
  std::size_t witnesses = 0;     ///< witnesses of the tree bound
  LpBound lp;
  double time_s = 0;                ///< all four [s]
  double combinatorial_time_s = 0;  ///< the first three [s]
};

/// Computes the bounds (for an infeasible problem every bound is 0). Throws
/// ParameterError for bad params.
LowerBound lowerBound(const CoverageProblem& problem, const LowerBoundParams& params = {});

}  // namespace scout::optimum
