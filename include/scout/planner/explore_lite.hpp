#pragma once
/// The frontier cost of ROS explore_lite (m-explore, hrnr/m-explore, ROS 1:
/// explore/src/frontier_search.cpp and explore/src/explore.cpp; the metric
/// min_frontier_size, default 0.5 m, replaced a count of cells, default 10,
/// after commit 18526a7), a classic baseline:
///
/// - frontier clusters as FrontierClusterSearch finds them
///   (frontier/frontier_clusters.hpp: unknown cells with a free 4-neighbour,
///   8-connected, met by a flood over the free space connected to the agent);
/// - a cluster is kept when size * resolution >= min_frontier_size
///   (searchFrom);
/// - cost = potential_scale * min_distance * resolution
///          - gain_scale * size * resolution      (frontierCost)
///   with min_distance in metres, as explore_lite has it: the distance term
///   is multiplied by the resolution twice, potential_scale * resolution^2 *
///   d [cells]. explore_lite's orientation_scale term is not in its cost
///   (the parameter is read and unused), so it is left out;
/// - the goal is the cluster of least cost, its target its centroid
///   (explore.cpp makePlan: target_position = frontier->centroid).
///
/// scout's grid has no metric scale, so `resolution` [m / cell] states one;
/// it sets the size threshold (0.5 m at 0.05 m / cell: 10 cells) and the
/// weight of distance against size (at the defaults 5e-5 per cell of
/// distance against 1 per frontier cell: the largest cluster wins, distance
/// breaks near ties). Ties go to the cluster the flood met first.
///
/// Where scout differs: explore_lite sends the centroid to move_base, which
/// may be unknown, occupied or away from the cluster. Here the agent goes to
/// the cluster's approach cell nearest the centroid (a free cell next to the
/// cluster that the flood reached; ties to the earlier in row-major order),
/// planned on the belief with unknown as free, as the other planners are. A
/// cluster whose only approach cell is the agent's own is skipped, as
/// explore_lite blacklists a goal it makes no progress towards. And
/// buildNewFrontier leaves the cluster's first cell out of its centroid sum
/// (while dividing by the full size) and out of min_distance; here every
/// cell counts.

#include <string>
#include <vector>

#include "scout/frontier/frontier_clusters.hpp"
#include "scout/planner/planner.hpp"
#include "scout/search/multi_goal.hpp"

namespace scout {

/// explore_lite's parameters under its ROS names, with its defaults.
struct ExploreLiteParams {
  double potential_scale = 1e-3;   ///< weight of the distance term, 0 .. 1e6
  double gain_scale = 1.0;         ///< weight of the size term, 0 .. 1e6
  double min_frontier_size = 0.5;  ///< smaller clusters are dropped [m], 0 .. 1e6
  /// Cell size [m / cell], 1e-6 .. 1e3; 0.05 is a typical costmap's.
  double resolution = 0.05;
  /// Throws ParameterError naming the parameter and its range.
  void validate() const;
};

/// Whether explore_lite keeps a cluster of `size` cells (size * resolution
/// >= min_frontier_size, in explore_lite's arithmetic).
[[nodiscard]] bool keepsCluster(const ExploreLiteParams& params, std::size_t size) noexcept;

/// explore_lite's frontierCost for a cluster [m]; lower is better.
[[nodiscard]] double exploreLiteCost(const ExploreLiteParams& params,
                                     const FrontierCluster& cluster) noexcept;

/// The approach cell the agent goes to for `cluster`: the one nearest the
/// centroid (Euclidean), ties to the earlier in row-major order, the agent's
/// own cell excluded. Returns false when no cell is left.
bool exploreLiteGoal(const FrontierCluster& cluster, Cell agent, Cell& goal) noexcept;

/// The planner "explore-lite". Decision::frontier holds the cells of every
/// cluster found (kept or not), Decision::sampled the goal of each kept
/// cluster, and Decision::candidates one candidate per kept cluster that has
/// a goal, in the flood's order: point = goal, h2 = path length [steps],
/// score = -cost; chosen is the least cost.
class ExploreLitePlanner final : public Planner {
 public:
  /// Throws ParameterError for invalid parameters or connectivity.
  ExploreLitePlanner(const ExploreLiteParams& params, Connectivity connectivity);
  [[nodiscard]] std::string name() const override { return "explore-lite"; }
  using Planner::decide;
  void decide(const PlanningContext& context, Decision& out) override;
  /// The clusters of the last decision, kept or not, in the flood's order.
  [[nodiscard]] const std::vector<FrontierCluster>& clusters() const noexcept { return clusters_; }
  [[nodiscard]] const ExploreLiteParams& params() const noexcept { return params_; }

 private:
  ExploreLiteParams params_;
  FrontierClusterSearch clusters_search_;
  std::vector<FrontierCluster> clusters_;
  std::vector<double> costs_;  // of the candidates
  search::MultiGoalSearch search_;
  search::PassabilityGrid passable_;
};

}  // namespace scout
