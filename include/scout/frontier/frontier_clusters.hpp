#pragma once
/// Frontier clusters as ROS explore_lite finds them (m-explore,
/// hrnr/m-explore, explore/src/frontier_search.cpp, FrontierSearch::searchFrom
/// and buildNewFrontier). Unlike the paper's frontier (frontier.hpp: known free
/// cells next to the unknown) explore_lite's frontier cells are the unknown
/// side of the edge:
///
/// - a frontier cell is an Unknown cell with at least one Free 4-neighbour
///   (isNewFrontierCell);
/// - a breadth-first flood from the agent over known Free cells, 4-connected,
///   meets frontier cells as the 4-neighbours of the cells it visits; each one
///   not yet in a cluster starts a new cluster, grown 8-connected over
///   frontier cells (buildNewFrontier). So the clusters are the 8-connected
///   components of the frontier cells that touch the free space connected to
///   the agent, in the order the flood meets them.
///
/// An 8-connected agent reaches the same free cells as the 4-connected flood:
/// a diagonal step needs both side cells free (motion.hpp), so the flood does
/// not depend on the motion model.

#include <cstdint>
#include <vector>

#include "scout/grid/grid.hpp"

namespace scout {

/// One frontier cluster (explore_lite's Frontier).
struct FrontierCluster {
  /// Its frontier cells in the order the 8-connected growth found them, the
  /// cell where the flood met the cluster first. size() is explore_lite's `size`.
  std::vector<Cell> cells;
  /// The cell nearest the agent by Euclidean distance, the first found among
  /// equals (explore_lite's `middle`).
  Cell nearest;
  /// Euclidean distance from the agent to `nearest` [cells] (explore_lite's
  /// `min_distance`, there in metres).
  double min_distance = 0;
  /// Mean of the cells' coordinates [cells] (explore_lite's `centroid`).
  double centroid_x = 0;
  double centroid_y = 0;
  /// Free cells 4-adjacent to a cell of the cluster that the flood reached
  /// (where the agent can stand next to the cluster), each once, in the order
  /// found; never empty.
  std::vector<Cell> approach;

  [[nodiscard]] std::size_t size() const noexcept { return cells.size(); }
};

/// explore_lite's frontier search with its buffers, reused between runs.
class FrontierClusterSearch {
 public:
  /// Finds the clusters of `known` seen from `agent` (which must be inside the
  /// grid) and overwrites `out` with them in the order the flood met them. No
  /// cluster when the agent's cell is not known Free.
  void run(const Grid<CellState>& known, Cell agent, std::vector<FrontierCluster>& out);
  /// Whether the last run's flood reached `cell`: a known Free cell connected to
  /// the agent through known Free cells.
  [[nodiscard]] bool reached(Cell cell) const noexcept {
    return reached_.contains(cell) && reached_(cell) == stamp_;
  }

 private:
  void grow(const Grid<CellState>& known, Cell seed, Cell agent, FrontierCluster& cluster);

  // Stamps let a run start without clearing the grids: a cell belongs to this
  // run's set when its value equals stamp_ (reached_, clustered_) or the
  // cluster's own stamp (approached_).
  std::uint32_t stamp_ = 0;
  std::uint32_t approach_stamp_ = 0;
  Grid<std::uint32_t> reached_;
  Grid<std::uint32_t> clustered_;
  Grid<std::uint32_t> approached_;
  std::vector<std::uint32_t> flood_;
  std::vector<std::uint32_t> growth_;
};

}  // namespace scout
