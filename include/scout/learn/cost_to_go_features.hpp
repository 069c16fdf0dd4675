#pragma once
/// The input of the learned cost-to-go model: what a candidate decision leaves
/// behind, at three scales, plus a few numbers. Unlike the paper's local state
/// (state.hpp) it sees the whole belief, so pockets left far behind are in
/// view, and it has a fixed size for every map size.
///
/// For candidate point p, with its temp_mask (the mask plus its newly explored
/// cells), W x H the map and L = max(W, H), the features are (float32, in order):
///   0  h1 / 100                    [cells / 100]
///   1  h2 / L                      path length over the map side
///   2  (p.x - a.x) / L, 3 (p.y - a.y) / L, with a the path's first cell (next
///      to the agent) or p itself for an empty path
///   4  p.x / W, 5 p.y / H
///   6  unknown fraction of the map after the candidate's scan
///   7  L / 100
///   then three views of 8 x 8 blocks, each block giving 2 values, the
///   fraction of its cells unknown in temp_mask and the fraction known to be
///   occupied (cells outside the map count as occupied, never unknown), in
///   order view, channel, block row, block column:
///   local  blocks of 4 x 4 cells, the 32 x 32 window whose corner is p - 16
///   middle blocks of 12 x 12 cells, the 96 x 96 window whose corner is p - 48
///   global the whole map, block (i, j) spanning columns floor(i W / 8) ..
///          floor((i + 1) W / 8) - 1 and rows alike
///   then 10 decision features (from 392 on), which compare the candidate with
///   the other reachable candidates of its decision (R; all candidates when
///   none is reachable) and look at what its scan leaves unseen around it.
///   They are in steps and cells, not shares of the map, because a step costs
///   the same on every map size:
///   392  (h1 - max_R h1) / 100
///   393  (h2 - min_R h2) / 100
///   394  (u - max_R u) / 100, u = h1 - 15 h2 (cost-utility 1:15's score)
///   395  the share of the other candidates of R with a higher u, 0 .. 1
///   396  Euclidean distance from p to the nearest other point of R / 100
///        (0 when there is none)
///   397  mean distance from p to the other points of R, minus the same mean
///        from a, / 100 (> 0: the candidate leads away from the rest)
///   398  unknown share of the 17 x 17 window centred on p after the scan
///   399  the same for the 49 x 49 window (cells outside the map are not unknown)
///   400  (cells of the 4-connected unknown regions the scan touches, minus
///        those it explores) / 1000: the pocket it leaves behind
///   401  log(1 + that count) / 10
///   Models of the older 392-feature layout read only the first 392.
///
/// Gains carry across sensors: every h1 above (features 0, 392, 394 and the
/// ranking 395) is h1 times the gain scale, 49 / A for a sensor whose
/// footprint covers A cells (setGainScale; planner_registry.hpp's
/// footprintBetaScale gives A / 49). At the paper's 7 x 7 square the scale is
/// 1 and the features are as trained; a range-20 laser's gains count 1/26 each,
/// so that a scan's worth of new cells weighs what it weighs at 7 x 7.
///
/// Two implementations that must agree: CostToGoFeatures (summed-area tables
/// and the unknown regions, by runs along rows, built once per decision;
/// temp_mask applied by subtracting the newly explored cells; distances looked
/// up) and referenceCostToGoFeatures (a temp_mask copy, a count per block and
/// a flood fill per candidate).

#include <cstdint>
#include <span>
#include <vector>

#include "scout/heuristic/candidate.hpp"
#include "scout/world/belief.hpp"

namespace scout::learn {

inline constexpr int kCostToGoScalars = 8;
inline constexpr int kCostToGoViewSide = 8;
/// The layout before the decision features, still read by older models.
inline constexpr int kCostToGoViewFeatures =
    kCostToGoScalars + 3 * 2 * kCostToGoViewSide * kCostToGoViewSide;  // 392
inline constexpr int kCostToGoDecisionFeatures = 10;
inline constexpr int kCostToGoFeatures = kCostToGoViewFeatures + kCostToGoDecisionFeatures;  // 402

/// The views (0 local, 1 middle, 2 global) and the decision features that
/// compute() fills. A model whose first layer gives a group zero weight needs
/// none of it, and skipping a view is most of a decision's cost (the 8
/// scalars are always filled).
struct CostToGoViews {
  bool view[3] = {true, true, true};
  bool decision = true;
  [[nodiscard]] bool any() const noexcept { return view[0] || view[1] || view[2] || decision; }
};
/// The groups that hold at least one of these feature indices.
CostToGoViews viewsOfInputs(std::span<const int> inputs);

class CostToGoFeatures {
 public:
  /// Features of every candidate of one decision, kCostToGoFeatures floats
  /// each, candidate after candidate. The values of a view left out of
  /// `views` are written as 0.
  void compute(const Belief& belief, std::span<const Candidate> candidates, std::span<float> out,
               CostToGoViews views = {});
  /// The gain scale of the file comment (1: gains as counted), > 0.
  void setGainScale(double scale);
  [[nodiscard]] double gainScale() const noexcept { return gain_scale_; }

 private:
  void labelUnknownRegions(const Mask& mask, int width, int height);

  std::vector<std::int32_t> unknown_;   // summed-area table, (W + 1) x (H + 1)
  std::vector<std::int32_t> occupied_;  // the same for known occupied cells
  std::vector<std::int32_t> region_;    // the run of unknown cells of each cell, -1 for known ones
  std::vector<std::int32_t> run_begin_, run_end_;  // a run's columns [begin, end)
  std::vector<std::int32_t> run_region_;           // a run's region: its first run
  std::vector<std::int32_t> region_size_;          // cells of the region whose first run is r
  std::vector<std::int32_t> region_seen_;          // the last candidate that counted a region
  std::vector<double> distance_;  // std::hypot(dx, dy) at dy W + dx, -1 until needed
  int distance_width_ = 0;
  double gain_scale_ = 1.0;
  static constexpr std::size_t kMaxDistanceCells = std::size_t{1} << 20;
};

/// The plain version (see the file comment), for tests.
void referenceCostToGoFeatures(const Belief& belief, std::span<const Candidate> candidates,
                               std::span<float> out, double gain_scale = 1.0);

}  // namespace scout::learn
