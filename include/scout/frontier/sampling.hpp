#pragma once
/// Choosing the N frontier points a decision evaluates.

#include <span>
#include <vector>

#include "scout/core/random.hpp"
#include "scout/grid/cell.hpp"

namespace scout {

struct SamplingParams {
  int n = 15;  ///< candidates per decision N, 1 .. 4096
  int k = 12;  ///< of which the nearest k, 0 .. N
  /// Also evaluate the nearest frontier planner's own choice (Yamauchi's cell:
  /// the frontier cell nearest by path length, planner/nearest_frontier.hpp)
  /// when the sample misses it, so that a planner ranking the candidates can
  /// always do what the nearest frontier would (FrontierPlanner).
  bool with_nearest = false;
  /// Throws ParameterError naming N or k and the allowed range.
  void validate() const;
};

/// Orders `frontier` by Euclidean distance to the agent (ties by row-major
/// position). If it has at most N cells, returns all of them in that order;
/// otherwise the k nearest, then N - k drawn uniformly without replacement from
/// the rest with `rng`, in the order drawn (a partial Fisher-Yates shuffle of
/// the rest in distance order). `frontier` is reordered in place.
void sampleFrontier(std::vector<Cell>& frontier, Cell agent, const SamplingParams& params, Rng& rng,
                    std::vector<Cell>& chosen);
/// The same choice as sampleFrontier (the same points in the same order, the
/// same draws from `rng`) without sorting or reordering the frontier: a
/// selection of the k nearest and of the drawn distance ranks, linear in the
/// frontier's size. On large maps the frontier holds tens of thousands of
/// cells and its full sort was half of a decision.
void selectFrontierSample(std::span<const Cell> frontier, Cell agent, const SamplingParams& params,
                          Rng& rng, std::vector<Cell>& chosen);
/// Convenience: the chosen points as a fresh vector.
std::vector<Cell> sampleFrontier(std::vector<Cell>& frontier, Cell agent,
                                 const SamplingParams& params, Rng& rng);

}  // namespace scout
