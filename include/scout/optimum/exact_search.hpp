#pragma once
/// The exact optimum on small maps: breadth first over (cell, heading, explored
/// set), a state dropped when another at the same cell and heading, reached no
/// later, has explored a superset. The first state meeting the end rule gives
/// the shortest walk.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "scout/optimum/coverage_problem.hpp"

namespace scout::optimum {

struct ExactParams {
  /// States kept before the search gives up, 1 .. 2^32.
  std::int64_t max_states = 2'000'000;
  void validate() const;
  friend bool operator==(const ExactParams&, const ExactParams&) = default;
};

enum class ExactStatus : std::uint8_t {
  Solved,      ///< the walk is a shortest one
  StateCap,    ///< max_states were kept before a walk was found: not solved
  Infeasible,  ///< no walk meets the end rule
};
const char* toString(ExactStatus status) noexcept;

struct ExactResult {
  ExactStatus status = ExactStatus::Infeasible;
  std::int64_t steps = -1;  ///< OPT [steps] (Solved only)
  std::vector<Cell> walk;   ///< a shortest walk, walk[0] = start (Solved only)
  std::size_t states = 0;   ///< states kept
  double time_s = 0;        ///< [s]
  [[nodiscard]] bool solved() const noexcept { return status == ExactStatus::Solved; }
};

/// Searches; a search over the cap is a value (StateCap), not an error. Throws
/// ParameterError for bad params.
ExactResult exactSearch(const CoverageProblem& problem, const ExactParams& params = {});

}  // namespace scout::optimum
