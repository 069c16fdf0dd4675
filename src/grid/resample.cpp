#include "scout/grid/resample.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "scout/core/error.hpp"

namespace scout {

namespace {

// x / y, snapped to an integer within rounding error (0.3 / 0.1 is 3).
double ratio(double x, double y) {
  const double v = x / y;
  const double r = std::round(v);
  return std::abs(v - r) < 1e-9 * std::max(1.0, std::abs(v)) ? r : v;
}

// Fine cells [first, last] overlapping coarse cell c (along one axis).
void fineRange(int c, double s, double r, int n, int& first, int& last) {
  first = static_cast<int>(std::floor(ratio(c * r, s)));
  last = static_cast<int>(std::ceil(ratio((c + 1) * r, s))) - 1;
  first = std::max(first, 0);
  last = std::min(last, n - 1);
}

}  // namespace

Grid<CellState> coarsen(const Grid<CellState>& fine, double source_resolution, double resolution) {
  requireInRange("source resolution", source_resolution, 1e-9, 1e9);
  requireInRange("resolution", resolution, source_resolution, 1e9);
  const double w = std::ceil(ratio(fine.width() * source_resolution, resolution));
  const double h = std::ceil(ratio(fine.height() * source_resolution, resolution));
  if (w * h > static_cast<double>(std::uint64_t{1} << 28)) {
    throw ParameterError("resolution", formatNumber(resolution),
                         "a resolution that gives at most 2^28 cells");
  }
  Grid<CellState> coarse(static_cast<int>(w), static_cast<int>(h), CellState::Free);
  for (int y = 0; y < coarse.height(); ++y) {
    int y0 = 0;
    int y1 = 0;
    fineRange(y, source_resolution, resolution, fine.height(), y0, y1);
    for (int x = 0; x < coarse.width(); ++x) {
      int x0 = 0;
      int x1 = 0;
      fineRange(x, source_resolution, resolution, fine.width(), x0, x1);
      CellState state = CellState::Free;
      for (int fy = y0; fy <= y1 && state != CellState::Occupied; ++fy) {
        for (int fx = x0; fx <= x1; ++fx) {
          const CellState f = fine(Cell{fx, fy});
          if (f == CellState::Occupied) {
            state = f;
            break;
          }
          if (f == CellState::Unknown) state = f;
        }
      }
      coarse(Cell{x, y}) = state;
    }
  }
  return coarse;
}

}  // namespace scout
