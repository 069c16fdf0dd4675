#pragma once
/// H4: fires next to small unexplored pockets, so the agent does not leave
/// islands of unexplored cells behind.

#include <array>

#include "scout/grid/grid.hpp"

namespace scout {

/// Filter i sums the mask over the s_i x s_i window centred at the point, centre
/// excluded, out-of-grid counted as explored; it fires when the sum is >= xi_i.
/// (The paper says "higher than"; 24 is the most the 5 x 5 filter can return, so
/// ">=" is the only reading under which it can fire.)
struct PocketFilterParams {
  std::array<int, 3> sizes{5, 7, 9};
  std::array<int, 3> thresholds{24, 47, 78};
  /// Throws ParameterError for an even or out-of-range size or a threshold
  /// outside [0, s*s - 1].
  void validate() const;
};

/// Which mask the filters read.
enum class PocketFilterMask : std::uint8_t {
  Current,  ///< the current mask (default: the pocket is visible before travelling)
  Temp,     ///< temp_mask, as the paper's text says (a constant when r >= 3)
};

/// 1 if any filter fires at `point` on `explored(cell) -> bool`, else 0.
template <typename Explored>
int pocketFilter(const PocketFilterParams& params, int width, int height, Cell point,
                 const Explored& explored) {
  for (std::size_t f = 0; f < params.sizes.size(); ++f) {
    const int half = params.sizes[f] / 2;
    // The filter fires when at most `allowed` window cells are unexplored, so
    // counting stops at the first one too many (near a frontier, very soon).
    const int allowed = params.sizes[f] * params.sizes[f] - 1 - params.thresholds[f];
    int unexplored = 0;
    for (int dy = -half; dy <= half && unexplored <= allowed; ++dy) {
      for (int dx = -half; dx <= half; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const Cell c{point.x + dx, point.y + dy};
        const bool inside = c.x >= 0 && c.y >= 0 && c.x < width && c.y < height;
        if (inside && !explored(c) && ++unexplored > allowed) break;
      }
    }
    if (unexplored <= allowed) return 1;
  }
  return 0;
}

}  // namespace scout
