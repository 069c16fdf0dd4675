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

#include "scout/heuristic/belief_passability.hpp"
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

  /// For a caller that reads only the best candidate (PlanningContext::best_only):
  /// the same choice as evaluate(), but candidates that provably cannot beat
  /// one already scored are neither swept nor listed, and the 4-connected
  /// search stops at the distance beyond which none can. `out` holds the
  /// candidates scored, in the order given; returns the best's index in it.
  ///
  /// The proof: without rays a step explores at most its leading edge, so a
  /// path of length L gains H1 <= u0 + e L (u0: unexplored cells seen from the
  /// agent's cell, e: the largest leading edge), and H1 <= the unexplored cells
  /// left; with gamma = delta = 0 that bounds H. Otherwise (rays, H3, H4) this
  /// is evaluate().
  int evaluateBest(const Belief& belief, Cell agent, std::span<const Cell> points,
                   std::vector<Candidate>& out);

  /// Search expansions of the last evaluate().
  [[nodiscard]] std::size_t expansions() const noexcept { return search_.expansions(); }
  [[nodiscard]] const EvaluatorParams& params() const noexcept { return params_; }

 private:
  void prepare(const Belief& belief);
  /// Path, H2, the sweep (H1) and H4 of candidate `c` for `point`, which the
  /// last search settled.
  void fill(const Belief& belief, Cell agent, Cell point, Candidate& c);
  void sweepPath(const Belief& belief, Cell agent, Candidate& c, std::uint32_t generation,
                 bool mark_last);
  std::size_t sweepEdges(const Belief& belief, Cell agent, const std::vector<Cell>& path,
                         std::uint32_t generation, bool mark_last);
  std::size_t sweepSquare(const std::vector<Cell>& path, Cell agent, std::uint32_t generation,
                          bool mark_last, int x_begin, int x_end);
  void sweepSquareDilated(const std::vector<Cell>& path, std::vector<std::uint32_t>& out);
  /// Unexplored cells of the footprint at `agent`, rays aside.
  [[nodiscard]] std::size_t unexploredSeenFrom(const Mask& mask, Cell agent) const;
  void updateExploredBits(const Belief& belief);

  EvaluatorParams params_;
  Footprint footprint_;
  FutureReturnModel* h3_;
  search::MultiGoalSearch search_;
  BeliefPassability passable_;
  Grid<std::uint32_t> stamp_;
  // Cells first seen from a candidate's own point (for temp-without-point).
  Grid<std::uint32_t> point_stamp_;
  std::uint32_t generation_ = 0;
  std::array<bool, 3> active_filters_{true, true, true};
  std::vector<double> h3_buffer_;
  /// Without occlusion, a step along direction d (index (dy+1)*3 + dx+1) sees
  /// only these offsets for the first time: the footprint's leading edge.
  std::vector<std::vector<Cell>> leading_edge_;
  /// The same edges as offsets of row-major indices on the current grid, for
  /// steps whose footprint lies inside it.
  std::vector<std::vector<std::ptrdiff_t>> leading_edge_index_;
  /// The cells a candidate's sweep has seen, one bit per cell, row-major
  /// (index y * width + x) and, for the square's column segments, column-major
  /// (x * height + y); all clear between sweeps.
  std::vector<std::uint64_t> seen_rows_;
  std::vector<std::uint64_t> seen_columns_;
  /// Square footprint without rays: leading edges are whole row and column
  /// segments, swept a word at a time against the belief's explored cells as
  /// bits in both layouts, kept up to date from the explored log.
  bool square_edges_ = false;
  std::vector<std::uint64_t> explored_rows_;
  std::vector<std::uint64_t> explored_columns_;
  /// The explored cells again, with every row starting a word (row_words_
  /// words a row), and the per-row intervals of a dilated sweep.
  std::vector<std::uint64_t> explored_aligned_;
  std::size_t row_words_ = 1;
  std::vector<std::uint64_t> intervals_;
  std::uint64_t bits_identity_ = 0;
  std::size_t bits_log_position_ = 0;
  /// With occlusion or the laser: the fast exact sweep (without, the leading
  /// edges above).
  std::optional<OccludedSweep> occluded_;
  std::vector<std::uint32_t> last_only_;
  /// Reach of the footprint from its centre [cells].
  int reach_ = 0;
  /// Most cells one step of a path can explore (the largest leading edge over
  /// the steps the connectivity allows); 0 with rays, where no bound is used.
  std::size_t max_step_gain_ = 0;
  /// The square footprint at the agent holds no unexplored cell (this
  /// decision): every step's sweep, the first too, is its leading edge.
  bool agent_square_explored_ = false;
  std::vector<std::uint32_t> scored_points_;  // evaluateBest: point index of each candidate
  std::vector<std::pair<double, std::size_t>> bound_order_;  // evaluateBest, 8-connected
};

/// The reference evaluation (see the file comment); same contract as
/// CandidateEvaluator::evaluate.
int evaluateReference(const EvaluatorParams& params, const Footprint& footprint,
                      FutureReturnModel* h3, const Belief& belief, Cell agent,
                      std::span<const Cell> points, std::vector<Candidate>& out);

}  // namespace scout
