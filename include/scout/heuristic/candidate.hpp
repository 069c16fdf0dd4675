#pragma once
/// A frontier point evaluated by a decision, with its heuristic terms.

#include <cstdint>
#include <vector>

#include "scout/grid/cell.hpp"

namespace scout {

struct Candidate {
  Cell point;              ///< the frontier point
  bool reachable = false;  ///< a path exists on the belief (unknown as free)
  std::vector<Cell> path;  ///< start excluded, point included
  double h1 = 0;           ///< cells newly explored along the path [cells]
  double h2 = 0;           ///< path length [steps] (octile length when 8-connected)
  double h3 = 0;           ///< learned expected future return
  double h4 = 0;           ///< 1 if a pocket filter fires, else 0
  double score = 0;        ///< alpha*H1 - beta*H2 + gamma*H3 + delta*H4
  /// Indices (row-major) of the cells explored in temp_mask but not in the mask,
  /// in increasing order. Lets an H3 model cut temp_mask windows without copies.
  std::vector<std::uint32_t> newly_explored;
};

}  // namespace scout
