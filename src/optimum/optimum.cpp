#include "scout/optimum/optimum.hpp"

#include <chrono>

#include "scout/core/error.hpp"

namespace scout::optimum {

void OptimumParams::validate() const {
  sensor.validate(connectivity);
  requireInRange<std::int64_t>("done_unexplored", done_unexplored, 0, std::int64_t{1} << 40);
  upper.validate();
  lower.validate();
  exact_params.validate();
}

OptimumResult solveOptimum(const OccupancyGrid& truth, Cell start, const OptimumParams& params) {
  params.validate();
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const CoverageProblem problem(truth, start, params.sensor, params.connectivity,
                                static_cast<std::size_t>(params.done_unexplored));
  OptimumResult result;
  result.problem_time_s = std::chrono::duration<double>(Clock::now() - t0).count();
  result.feasible = problem.feasible();
  result.coverable = problem.targetCount();
  result.reachable = problem.vertexCount();
  result.upper = upperBound(problem, params.upper);
  result.lower = lowerBound(problem, params.lower);
  if (params.exact) result.exact = exactSearch(problem, params.exact_params);
  result.time_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return result;
}

}  // namespace scout::optimum
