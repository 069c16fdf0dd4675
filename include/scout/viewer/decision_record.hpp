#pragma once
/// A decision as an episode's outputs keep it after the run (the pictures and
/// replay.html): the frontier, the sampled points and every evaluated candidate
/// with its heuristic terms, score and path. Kept compact while the episode
/// runs (a 2048 x 2048 map makes thousands of decisions): paths as move
/// strings, the frontier as its change since the previous decision.

#include <cstdint>
#include <string>
#include <vector>

#include "scout/grid/cell.hpp"
#include "scout/planner/planner.hpp"

namespace scout::viewer {

/// One evaluated candidate of a decision.
struct CandidateRecord {
  Cell point;  ///< the frontier point
  /// The path from the agent (excluded) to the point (included), one character
  /// per step (encodeMoves, replay_document.hpp).
  std::string moves;
  double h1 = 0;     ///< cells newly explored along the path [cells]
  double h2 = 0;     ///< path length [steps]
  double h3 = 0;     ///< learned expected future return
  double h4 = 0;     ///< pocket filter term
  double score = 0;  ///< the planner's score (higher is chosen)
};

struct DecisionRecord {
  std::int64_t step = 0;  ///< steps taken when the decision was made [steps]
  Cell agent;             ///< where the agent stood
  /// Row-major indices, sorted, of the frontier cells that are new since the
  /// previous decision, and of those no longer on the frontier.
  std::vector<std::uint32_t> frontier_added;
  std::vector<std::uint32_t> frontier_removed;
  std::vector<Cell> sampled;
  std::vector<CandidateRecord> candidates;
  int chosen = -1;  ///< index into candidates, -1 when none was reachable
  bool fallback = false;
  bool exhaustive = false;
  std::vector<Cell> chosen_path;  ///< the chosen candidate's path, empty when none

  [[nodiscard]] const std::vector<Cell>& chosenPath() const noexcept { return chosen_path; }
};

/// Records an episode's decisions in order (the frontier deltas need the
/// previous decision's frontier).
class DecisionRecorder {
 public:
  /// `decision` was made at `agent` after `step` steps on a map `width` cells wide.
  DecisionRecord record(const Decision& decision, Cell agent, std::int64_t step, int width);

 private:
  std::vector<std::uint32_t> frontier_;  ///< the previous decision's, sorted
};

}  // namespace scout::viewer
