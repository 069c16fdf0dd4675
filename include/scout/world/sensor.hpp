#pragma once
/// The agent's sensor: which cells one scan explores.

#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "scout/grid/grid.hpp"

namespace scout {

enum class SensorShape : std::uint8_t {
  Square,  ///< Chebyshev distance <= radius (paper default: the 7 x 7 block for r = 3)
  Circle,  ///< Euclidean distance <= radius
};

const char* toString(SensorShape shape) noexcept;
/// Parses "square" or "circle"; throws ParameterError otherwise.
SensorShape parseSensorShape(const std::string& name);

struct SensorModel {
  SensorShape shape = SensorShape::Square;
  int radius = 3;          ///< [cells], 1 .. 64
  bool occlusion = false;  ///< line of sight: a ray crossing an occupied cell is stopped
  /// Throws ParameterError for a radius out of range, or when the footprint does
  /// not contain the motion neighbourhood (so the next cell would be entered unseen).
  void validate(Connectivity connectivity) const;
};

/// The precomputed cells of a sensor footprint, relative to the agent.
class Footprint {
 public:
  explicit Footprint(const SensorModel& model);

  [[nodiscard]] const SensorModel& model() const noexcept { return model_; }
  /// Offsets in row-major order, the agent's own cell (0, 0) included.
  [[nodiscard]] const std::vector<Cell>& offsets() const noexcept { return offsets_; }

  /// Calls visit(cell) for every in-grid cell seen from `agent`. `blocked(cell)`
  /// says whether a cell stops rays (used only with occlusion). A cell is seen when
  /// the Bresenham line from the agent to it crosses no blocking cell before it;
  /// the first blocking cell on a ray is itself seen.
  template <typename Blocked, typename Visit>
  void forEachVisible(int width, int height, Cell agent, const Blocked& blocked,
                      const Visit& visit) const {
    forEachVisible(width, height, agent, blocked, visit, [](Cell) { return false; });
  }
  /// The same, but cells with skip(cell) are left out before their line of
  /// sight is traced: a scan that only needs the unexplored cells skips the rest.
  template <typename Blocked, typename Visit, typename Skip>
  void forEachVisible(int width, int height, Cell agent, const Blocked& blocked, const Visit& visit,
                      const Skip& skip) const {
    for (const Cell offset : offsets_) {
      const Cell cell = agent + offset;
      if (cell.x < 0 || cell.y < 0 || cell.x >= width || cell.y >= height) continue;
      if (skip(cell)) continue;
      if (model_.occlusion && !lineOfSight(agent, cell, blocked)) continue;
      visit(cell);
    }
  }

  /// Whether the Bresenham line from `from` to `to` crosses no blocking cell
  /// before `to`; blocked(c) is asked for the cells in between, in order from
  /// `from`, until one blocks. The cells asked depend only on to - from.
  template <typename Blocked>
  static bool lineOfSight(Cell from, Cell to, const Blocked& blocked) {
    const int dx = std::abs(to.x - from.x);
    const int dy = -std::abs(to.y - from.y);
    const int sx = from.x < to.x ? 1 : -1;
    const int sy = from.y < to.y ? 1 : -1;
    int err = dx + dy;
    Cell c = from;
    while (!(c == to)) {
      if (!(c == from) && blocked(c)) return false;
      const int e2 = 2 * err;
      if (e2 >= dy) {
        err += dy;
        c.x += sx;
      }
      if (e2 <= dx) {
        err += dx;
        c.y += sy;
      }
    }
    return true;
  }

 private:
  SensorModel model_;
  std::vector<Cell> offsets_;
};

}  // namespace scout
