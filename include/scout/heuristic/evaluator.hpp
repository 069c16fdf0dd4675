#pragma once
/// Evaluating a decision's candidates: paths on the belief (unknown as free),
/// temp_mask, H1..H4 and the score H = alpha*H1 - beta*H2 + gamma*H3 + delta*H4.
///
/// Two implementations that must agree exactly: CandidateEvaluator (one
/// multi-goal search per decision, temp_mask as a stamped overlay, no copies) and
/// evaluateReference (per-candidate A*, a full temp_mask copy per candidate), the
/// plain, obviously correct version that tests compare the fast one with.

#include <optional>
#include <span>
#include <vector>

#include "scout/heuristic/candidate.hpp"
#include "scout/heuristic/future_return.hpp"
#include "scout/heuristic/occluded_sweep.hpp"
#include "scout/heuristic/pocket_filter.hpp"
#include "scout/search/multi_goal.hpp"
#include "scout/world/belief.hpp"
#include "scout/world/sensor.hpp"

namespace scout {

/// Weights of H. None may be negative: a negative weight turns a gain into a cost.
struct HeuristicWeights {
  double alpha = 1;  ///< H1, newly explored cells, 0 .. 1e6
  double beta = 15;  ///< H2, path length, 0 .. 1e6
  double gamma = 0;  ///< H3, learned future return, 0 .. 1e6
  double delta = 0;  ///< H4, pocket filters, 0 .. 1e6
  void validate() const;
};

struct EvaluatorParams {
  HeuristicWeights weights;
  PocketFilterParams filters;  ///< sizes, thresholds and the reading's filter options
  PocketFilterMask filter_mask = PocketFilterMask::Current;  ///< the mask H4 reads
  Connectivity connectivity = Connectivity::Four;
  void validate() const;
};

/// Index of the best reachable candidate (argmax of score, ties to the earlier
/// candidate), or -1 when there is none.
int bestCandidate(std::span<const Candidate> candidates);

class CandidateEvaluator {
 public:
  /// `h3` may be null when gamma is 0; it must outlive the evaluator.
  CandidateEvaluator(const EvaluatorParams& params, const Footprint& footprint,
                     FutureReturnModel* h3 = nullptr);

  /// Evaluates `points` from `agent`: `out` receives the reachable ones, in the
  /// order given, with their paths and terms. Returns bestCandidate(out).
  int evaluate(const Belief& belief, Cell agent, std::span<const Cell> points,
               std::vector<Candidate>& out);

  /// Search expansions of the last evaluate().
  [[nodiscard]] std::size_t expansions() const noexcept { return search_.expansions(); }
  [[nodiscard]] const EvaluatorParams& params() const noexcept { return params_; }

 private:
  void updatePassability(const Belief& belief);
  void sweepPath(const Belief& belief, Cell agent, Candidate& c, std::uint32_t generation,
                 bool mark_last);

  EvaluatorParams params_;
  Footprint footprint_;
  FutureReturnModel* h3_;
  search::MultiGoalSearch search_;
  // Passability of the belief (unknown as free), kept up to date from the
  // belief's explored log rather than rebuilt per decision.
  search::PassabilityGrid passable_;
  std::uint64_t passable_identity_ = 0;
  std::size_t passable_log_position_ = 0;
  Grid<std::uint32_t> stamp_;
  // Cells first seen from a candidate's own point (for temp-without-point).
  Grid<std::uint32_t> point_stamp_;
  std::uint32_t generation_ = 0;
  std::array<bool, 3> active_filters_{true, true, true};
  std::vector<double> h3_buffer_;
  /// Without occlusion, a step along direction d (index (dy+1)*3 + dx+1) sees
  /// only these offsets for the first time: the footprint's leading edge.
  std::vector<std::vector<Cell>> leading_edge_;
  /// With occlusion or the laser: the fast exact sweep (without, the leading
  /// edges above).
  std::optional<OccludedSweep> occluded_;
  std::vector<std::uint32_t> last_only_;
  /// Reach of the footprint from its centre [cells], and per row the columns
  /// of the first and last cell a sweep explores (without occlusion).
  int reach_ = 0;
  std::vector<int> row_first_;
  std::vector<int> row_last_;
};

/// The reference evaluation (see the file comment); same contract as
/// CandidateEvaluator::evaluate.
int evaluateReference(const EvaluatorParams& params, const Footprint& footprint,
                      FutureReturnModel* h3, const Belief& belief, Cell agent,
                      std::span<const Cell> points, std::vector<Candidate>& out);

}  // namespace scout
