#pragma once
/// The linear-programming lower bound (GLPK): a relaxation of the walk as a
/// flow of steps from the start in which every cell of C that the start's scan
/// misses must be newly explored by some step. docs/optimum.md proves that every
/// walk is a feasible point of it, so its optimum bounds the shortest walk.

#include <cstddef>
#include <cstdint>
#include <string>

#include "scout/optimum/coverage_problem.hpp"

namespace scout::optimum {

struct LpBoundParams {
  double time_limit_s = 120;  ///< GLPK's simplex time limit [s], > 0 .. 86400
  /// Largest LP built, in nonzeros of its matrix, 1 .. 2^31 (bigger: not solved).
  std::int64_t max_nonzeros = 20'000'000;
  void validate() const;
  friend bool operator==(const LpBoundParams&, const LpBoundParams&) = default;
};

/// How the LP ended; only Optimal gives a bound.
enum class LpStatus : std::uint8_t { Off, Optimal, TimeLimit, TooLarge, Failed };
const char* toString(LpStatus status) noexcept;

struct LpBound {
  LpStatus status = LpStatus::Off;
  double value = 0;         ///< the LP optimum [steps] (Optimal only)
  std::int64_t steps = 0;   ///< ceil(value), 0 unless Optimal [steps]
  std::size_t columns = 0;  ///< variables
  std::size_t rows = 0;     ///< constraints
  std::size_t nonzeros = 0;
  double time_s = 0;  ///< [s]
};

/// Builds and solves the LP. Throws ParameterError for bad params.
LpBound lpBound(const CoverageProblem& problem, const LpBoundParams& params = {});

}  // namespace scout::optimum
