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
///
/// Two implementations that must agree: CostToGoFeatures (summed-area tables
/// built once per decision, temp_mask applied by subtracting the newly explored
/// cells) and referenceCostToGoFeatures (a temp_mask copy and a count per
/// block).

#include <cstdint>
#include <span>
#include <vector>

#include "scout/heuristic/candidate.hpp"
#include "scout/world/belief.hpp"

namespace scout::learn {

inline constexpr int kCostToGoScalars = 8;
inline constexpr int kCostToGoViewSide = 8;
inline constexpr int kCostToGoFeatures =
    kCostToGoScalars + 3 * 2 * kCostToGoViewSide * kCostToGoViewSide;  // 392

/// The views (0 local, 1 middle, 2 global) that compute() fills. A model
/// whose first layer gives a view zero weight needs none of it, and skipping
/// it is most of a decision's cost (the 8 scalars are always filled).
struct CostToGoViews {
  bool view[3] = {true, true, true};
  [[nodiscard]] bool any() const noexcept { return view[0] || view[1] || view[2]; }
};
/// The views that hold at least one of these feature indices.
CostToGoViews viewsOfInputs(std::span<const int> inputs);

class CostToGoFeatures {
 public:
  /// Features of every candidate of one decision, kCostToGoFeatures floats
  /// each, candidate after candidate. The values of a view left out of
  /// `views` are written as 0.
  void compute(const Belief& belief, std::span<const Candidate> candidates, std::span<float> out,
               CostToGoViews views = {});

 private:
  std::vector<std::int32_t> unknown_;   // summed-area table, (W + 1) x (H + 1)
  std::vector<std::int32_t> occupied_;  // the same for known occupied cells
};

/// The plain version (see the file comment), for tests.
void referenceCostToGoFeatures(const Belief& belief, std::span<const Candidate> candidates,
                               std::span<float> out);

}  // namespace scout::learn
