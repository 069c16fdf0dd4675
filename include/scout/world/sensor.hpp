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
  Laser,   ///< beams over a field of view around the heading, ray cast (LaserParams)
};

const char* toString(SensorShape shape) noexcept;
/// Parses "square", "circle" or "laser"; throws ParameterError otherwise.
SensorShape parseSensorShape(const std::string& name);

/// The heading before the first step: +x (east, increasing column).
inline constexpr Cell kInitialHeading{1, 0};

/// A planar laser scanner (as HouseExpo and ARiADNE simulate one). Beam b of B
/// points at heading - fov / 2 + fov (b + 0.5) / B, the heading being the
/// direction of the agent's last step (kInitialHeading before the first) in
/// grid coordinates (x = column, y = row). A beam starts at the centre of the
/// agent's cell and explores every cell its segment of length `range` passes
/// through (a cell counts when the beam enters it at a distance <= its range),
/// in order, up to and including the first occupied cell; where it passes
/// exactly through a cell corner, the cell beside it in x is taken first, so a
/// beam never slips between two diagonal neighbours. The agent's own cell and
/// its 8 neighbours are always explored too (a contact ring, so the agent
/// never steps into a cell it has not seen).
///
/// Range noise: with range_noise = sigma > 0, beam b's range at a scan is
/// range + sigma z, z a standard normal truncated to [-3, 3], drawn from a hash
/// of (noise_seed, the agent's cell, the heading, b). The same pose gives the
/// same ranges, so the sensor stays deterministic and H1 predicts the noisy
/// scan exactly. Noise changes only how far a beam reaches: what it explores
/// are the true cells along it, never past the first occupied one, and the
/// true map is never changed.
struct LaserParams {
  double range = 25;             ///< [cells], 1 .. 256
  double fov = 360;              ///< field of view [degrees], > 0 .. 360
  int beams = 360;               ///< number of beams, 1 .. 8192
  double range_noise = 0;        ///< sigma [cells], 0 .. range / 3
  std::uint64_t noise_seed = 0;  ///< seed of the noise (its own, not the episode's)
  void validate() const;
  friend bool operator==(const LaserParams&, const LaserParams&) = default;
};

struct SensorModel {
  SensorModel() = default;
  /// Square or circle as {shape, radius, occlusion}; the laser with its parameters.
  SensorModel(SensorShape shape_, int radius_, bool occlusion_ = false, LaserParams laser_ = {})
      : shape(shape_), radius(radius_), occlusion(occlusion_), laser(laser_) {}

  SensorShape shape = SensorShape::Square;
  int radius = 3;          ///< [cells], 1 .. 64 (square and circle)
  bool occlusion = false;  ///< line of sight: a ray crossing an occupied cell is stopped
  LaserParams laser;       ///< shape == Laser only; the laser always ray casts
  /// Throws ParameterError for a radius or laser parameter out of range, or when
  /// the footprint does not contain the motion neighbourhood (so the next cell
  /// would be entered unseen).
  void validate(Connectivity connectivity) const;
  /// Whether scans cast rays (occlusion, or the laser), so that what is seen
  /// depends on the map and not only on the offsets.
  [[nodiscard]] bool castsRays() const noexcept { return occlusion || shape == SensorShape::Laser; }
};

/// The precomputed cells of a sensor footprint, relative to the agent.
class Footprint {
 public:
  explicit Footprint(const SensorModel& model);

  [[nodiscard]] const SensorModel& model() const noexcept { return model_; }
  /// Offsets in row-major order, the agent's own cell (0, 0) included. For the
  /// laser: every cell any beam of any heading can reach (a bound).
  [[nodiscard]] const std::vector<Cell>& offsets() const noexcept { return offsets_; }

  /// Calls visit(cell) for every in-grid cell seen from `agent` heading along
  /// `heading` (a step direction, components in -1 .. 1; only the laser uses
  /// it; {0, 0} means kInitialHeading). `blocked(cell)` says whether a cell
  /// stops rays (used with occlusion and by the laser). Square and circle: a
  /// cell is seen when the Bresenham line from the agent to it crosses no
  /// blocking cell before it; the first blocking cell on a ray is itself seen;
  /// each cell is visited once. Laser: see LaserParams; a cell several beams
  /// cross may be visited more than once.
  template <typename Blocked, typename Visit>
  void forEachVisible(int width, int height, Cell agent, Cell heading, const Blocked& blocked,
                      const Visit& visit) const {
    forEachVisible(width, height, agent, heading, blocked, visit, [](Cell) { return false; });
  }
  /// The same, but cells with skip(cell) are left out before their line of
  /// sight is traced: a scan that only needs the unexplored cells skips the
  /// rest. (The laser's beams still pass through skipped cells.)
  template <typename Blocked, typename Visit, typename Skip>
  void forEachVisible(int width, int height, Cell agent, Cell heading, const Blocked& blocked,
                      const Visit& visit, const Skip& skip) const {
    if (model_.shape == SensorShape::Laser) {
      forEachLaserCell(width, height, agent, heading, blocked, visit, skip);
      return;
    }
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
  struct RayCell {
    Cell offset;
    float distance;  ///< where the beam enters the cell [cells]
  };
  struct Rays {
    std::vector<RayCell> cells;        ///< every beam's cells, beam after beam
    std::vector<std::uint32_t> begin;  ///< beam b: cells[begin[b] .. begin[b + 1])
  };

  static std::size_t headingIndex(Cell heading) noexcept {
    if (heading.x == 0 && heading.y == 0) heading = kInitialHeading;
    return static_cast<std::size_t>((heading.y + 1) * 3 + heading.x + 1);
  }
  /// Range of beam b at a pose [cells] (the nominal range without noise).
  [[nodiscard]] double beamRange(Cell agent, std::size_t heading, std::size_t beam) const noexcept;

  template <typename Blocked, typename Visit, typename Skip>
  void forEachLaserCell(int width, int height, Cell agent, Cell heading, const Blocked& blocked,
                        const Visit& visit, const Skip& skip) const {
    const auto inside = [width, height](Cell c) {
      return c.x >= 0 && c.y >= 0 && c.x < width && c.y < height;
    };
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const Cell c = agent + Cell{dx, dy};
        if (inside(c) && !skip(c)) visit(c);
      }
    }
    const std::size_t h = headingIndex(heading);
    const Rays& rays = rays_[h];
    const bool noisy = model_.laser.range_noise > 0;
    const double nominal = model_.laser.range;
    for (std::size_t b = 0; b + 1 < rays.begin.size(); ++b) {
      const double range = noisy ? beamRange(agent, h, b) : nominal;
      for (std::uint32_t i = rays.begin[b]; i < rays.begin[b + 1]; ++i) {
        const RayCell& rc = rays.cells[i];
        if (rc.distance > range) break;
        const Cell c = agent + rc.offset;
        if (!inside(c)) break;
        if (!skip(c)) visit(c);
        if (blocked(c)) break;
      }
    }
  }

  SensorModel model_;
  std::vector<Cell> offsets_;
  std::vector<Rays> rays_;  ///< laser: per heading index (dy + 1) * 3 + dx + 1
};

}  // namespace scout
