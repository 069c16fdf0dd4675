#pragma once
/// A decision as an episode's outputs keep it after the run (the pictures and
/// replay.html): the frontier, the sampled points and every evaluated candidate
/// with its heuristic terms, score and path.

#include <cstdint>
#include <vector>

#include "scout/grid/cell.hpp"
#include "scout/planner/planner.hpp"

namespace scout::viewer {

/// One evaluated candidate of a decision.
struct CandidateRecord {
  Cell point;              ///< the frontier point
  std::vector<Cell> path;  ///< from the agent (excluded) to the point (included)
  double h1 = 0;           ///< cells newly explored along the path [cells]
  double h2 = 0;           ///< path length [steps]
  double h3 = 0;           ///< learned expected future return
  double h4 = 0;           ///< pocket filter term
  double score = 0;        ///< the planner's score (higher is chosen)
};

struct DecisionRecord {
  std::int64_t step = 0;  ///< steps taken when the decision was made [steps]
  Cell agent;             ///< where the agent stood
  std::vector<Cell> frontier;
  std::vector<Cell> sampled;
  std::vector<CandidateRecord> candidates;
  int chosen = -1;  ///< index into candidates, -1 when none was reachable
  bool fallback = false;
  bool exhaustive = false;

  /// The chosen candidate's path, empty when none was chosen.
  [[nodiscard]] const std::vector<Cell>& chosenPath() const noexcept;
};

/// Copies what the outputs need out of `decision` (made at `agent` after `step` steps).
DecisionRecord recordDecision(const Decision& decision, Cell agent, std::int64_t step);

}  // namespace scout::viewer
