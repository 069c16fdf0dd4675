#pragma once
/// The paper's random maps: axis-aligned rectangular obstacles on an empty grid.

#include <cstdint>

#include "scout/grid/grid.hpp"

namespace scout {

/// Parameters of the random-rectangles generator. The density of each map is
/// drawn uniformly from [density_min, density_max]; then rectangles of height and
/// width uniform in [1, max_obstacle_size] are placed uniformly among the
/// positions where they fit (overlaps allowed) until the occupied fraction
/// reaches that density (the last one may overshoot). No border wall.
/// The defaults of the density range and s_max are calibrated against the
/// paper's parameter-variation table (`scout reproduce calibrate`: 112 maps x 10
/// episodes on calibration seeds put mu within 2.7 % and sigma within 25 % of
/// the paper on every row; docs/results/paper.md has the search).
struct RandomRectanglesParams {
  int width = 50;             ///< [cells], 1 .. 16384
  int height = 50;            ///< [cells], 1 .. 16384
  double density_min = 0.20;  ///< occupied fraction, 0 .. 0.9
  double density_max = 0.45;  ///< occupied fraction, density_min .. 0.9
  int max_obstacle_size = 7;  ///< s_max [cells], 1 .. 4096
  /// Throws ParameterError naming the first bad parameter and its allowed range.
  void validate() const;
};

/// Generates a map. Draw order, fixed so a seed means the same map everywhere:
/// density; then per rectangle height, width, left x, top y.
OccupancyGrid generateRandomRectangles(const RandomRectanglesParams& params, std::uint64_t seed);

}  // namespace scout
