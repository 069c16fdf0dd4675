#pragma once
/// The offline coverage problem on the true map: the cells an episode must
/// explore (C, with the episode's end rule), the cells a walk may stand on (R),
/// the motion model and, for every cell of R, what the episode's scan explores
/// there. Everything the bounds and the exact search share.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "scout/grid/grid.hpp"
#include "scout/world/coverage.hpp"
#include "scout/world/sensor.hpp"

namespace scout::optimum {

/// Number of heading slots: the 8 step directions in kNeighbourOffsets order.
inline constexpr int kHeadings = 8;
/// The slot of kInitialHeading (+x), the heading of the first scan.
inline constexpr int kInitialHeadingSlot = 2;
/// The slot of a step direction (a kNeighbourOffsets entry); {0, 0} gives the
/// initial slot.
int headingSlot(Cell step) noexcept;

/// The instance. Vertices are the cells of R (free, reachable from the start),
/// numbered in row-major order; targets are the cells of C, numbered in
/// row-major order. Scans are taken on the truth exactly as Belief::scan takes
/// them (Footprint::forEachVisible, rays stopped by occupied cells).
class CoverageProblem {
 public:
  /// Throws ParameterError for an invalid sensor (for this connectivity) or a
  /// start that is not a free cell of `truth`. `truth` must outlive the problem.
  CoverageProblem(const OccupancyGrid& truth, Cell start, const SensorModel& sensor,
                  Connectivity connectivity, std::size_t done_unexplored = 0);

  [[nodiscard]] const OccupancyGrid& truth() const noexcept { return *truth_; }
  [[nodiscard]] Cell start() const noexcept { return start_; }
  [[nodiscard]] const SensorModel& sensor() const noexcept { return footprint_.model(); }
  [[nodiscard]] const Footprint& footprint() const noexcept { return footprint_; }
  [[nodiscard]] Connectivity connectivity() const noexcept { return connectivity_; }
  /// R and C as the episode computes them (coverageTarget), with its end rule.
  [[nodiscard]] const CoverageTarget& target() const noexcept { return target_; }

  /// |R| and the cells of R.
  [[nodiscard]] std::size_t vertexCount() const noexcept { return vertex_cells_.size(); }
  [[nodiscard]] Cell vertexCell(std::size_t v) const noexcept { return vertex_cells_[v]; }
  /// The vertex of a cell, -1 outside R.
  [[nodiscard]] std::int32_t vertexOf(Cell c) const noexcept {
    return truth_->contains(c) ? vertex_id_(c) : -1;
  }
  [[nodiscard]] std::uint32_t startVertex() const noexcept { return start_vertex_; }

  /// |C| and the cells of C.
  [[nodiscard]] std::size_t targetCount() const noexcept { return target_cells_.size(); }
  [[nodiscard]] Cell targetCell(std::size_t t) const noexcept { return target_cells_[t]; }
  /// Whether target t is a free cell (the only kind the end rule counts when
  /// done_unexplored > 0).
  [[nodiscard]] bool targetFree(std::size_t t) const noexcept { return target_free_[t] != 0; }
  [[nodiscard]] std::size_t freeTargetCount() const noexcept {
    return target_.coverable_free_count;
  }

  /// Whether the scan depends on the heading (the laser); otherwise every
  /// heading slot gives the same set.
  [[nodiscard]] bool headingDependent() const noexcept { return heading_dependent_; }
  /// The targets a scan at vertex v heading along slot h explores.
  [[nodiscard]] std::span<const std::uint32_t> seen(std::size_t v, int h) const noexcept;
  /// The targets some heading's scan at v explores (the union over slots).
  [[nodiscard]] std::span<const std::uint32_t> seenAny(std::size_t v) const noexcept;
  /// The targets every heading's scan at v explores (the intersection).
  [[nodiscard]] std::span<const std::uint32_t> seenAlways(std::size_t v) const noexcept;

  /// The legal steps from v: (vertex, heading slot) in kNeighbourOffsets order.
  struct Move {
    std::uint32_t to;
    std::uint8_t slot;
  };
  [[nodiscard]] std::span<const Move> moves(std::size_t v) const noexcept {
    return {moves_.data() + move_begin_[v], moves_.data() + move_begin_[v + 1]};
  }

  /// Steps [steps] from the sources to every vertex (breadth first; unit cost
  /// per step, diagonal or not), -1 where unreachable.
  [[nodiscard]] std::vector<std::int32_t> stepDistances(
      std::span<const std::uint32_t> sources) const;
  /// A shortest walk in steps from `from` to the goal whose stepDistances are
  /// `to_goal`, `from` excluded, as vertices; ties broken by the fixed neighbour
  /// order, so the walk is the same on every call. Nothing when unreachable.
  void appendShortestPath(std::uint32_t from, std::span<const std::int32_t> to_goal,
                          std::vector<std::uint32_t>& out) const;

  /// The end rule on counts: done when every target is explored
  /// (done_unexplored == 0) or at most done_unexplored free targets are not.
  [[nodiscard]] bool done(std::size_t covered, std::size_t covered_free) const noexcept {
    return target_.done_unexplored == 0
               ? covered >= targetCount()
               : freeTargetCount() - covered_free <= target_.done_unexplored;
  }

  /// Whether some walk can meet the end rule: every target that must be seen
  /// is seen from some vertex.
  [[nodiscard]] bool feasible() const noexcept { return feasible_; }

 private:
  const OccupancyGrid* truth_;
  Cell start_;
  Footprint footprint_;
  Connectivity connectivity_;
  CoverageTarget target_;
  std::vector<Cell> vertex_cells_;
  Grid<std::int32_t> vertex_id_;
  std::uint32_t start_vertex_ = 0;
  std::vector<Cell> target_cells_;
  std::vector<std::uint8_t> target_free_;
  bool heading_dependent_ = false;
  bool feasible_ = true;
  // Scan sets: slot-major blocks (one block when heading-independent), then the
  // union and the intersection, each as offsets into one flat array.
  std::vector<std::uint32_t> seen_cells_;
  std::vector<std::size_t> seen_begin_;
  std::vector<Move> moves_;
  std::vector<std::size_t> move_begin_;
};

}  // namespace scout::optimum
