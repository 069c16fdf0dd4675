#pragma once
/// The Sobel frontier kept up to date incrementally: after each decision only
/// the cells near newly explored ones are re-examined (a Sobel response depends
/// on the 3 x 3 window alone), so the cost follows what changed, not the map
/// size. Gives exactly the set sobelFrontier() finds.

#include <cstdint>
#include <vector>

#include "scout/grid/grid.hpp"
#include "scout/world/belief.hpp"

namespace scout {

class FrontierTracker {
 public:
  /// Brings the frontier up to date with `belief`. A different belief (or one
  /// that went backwards) triggers a full rebuild.
  void update(const Belief& belief);
  /// Appends the frontier cells, `agent` excluded, in an order that depends only
  /// on the history of updates (callers that need an order sort).
  void collect(Cell agent, std::vector<Cell>& out) const;
  [[nodiscard]] std::size_t size() const noexcept { return cells_.size(); }

 private:
  void reset(const Belief& belief);
  void refresh(const Belief& belief, std::size_t index);

  std::uint64_t identity_ = 0;
  std::size_t log_position_ = 0;
  Grid<std::int32_t> position_;  ///< index into cells_, -1 when not a frontier cell
  std::vector<std::uint32_t> cells_;
  // Cells to re-examine in one update, each once (newly explored cells come in
  // blocks whose 3 x 3 neighbourhoods overlap).
  Grid<std::uint32_t> queued_;
  std::uint32_t update_count_ = 0;
  std::vector<std::uint32_t> dirty_;
};

}  // namespace scout
