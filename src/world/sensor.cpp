#include "scout/world/sensor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "scout/core/error.hpp"
#include "scout/core/random.hpp"

namespace scout {

const char* toString(SensorShape shape) noexcept {
  switch (shape) {
    case SensorShape::Square:
      return "square";
    case SensorShape::Circle:
      return "circle";
    case SensorShape::Laser:
      break;
  }
  return "laser";
}

SensorShape parseSensorShape(const std::string& name) {
  if (name == "square") return SensorShape::Square;
  if (name == "circle") return SensorShape::Circle;
  if (name == "laser") return SensorShape::Laser;
  throw ParameterError("sensor", name, "one of: square, circle, laser");
}

void LaserParams::validate() const {
  requireInRange("laser range", range, 1.0, 256.0);
  if (!(fov > 0 && fov <= 360)) {
    throw ParameterError("laser fov", formatNumber(fov), "a field of view in (0, 360] degrees");
  }
  requireInRange("laser beams", beams, 1, 8192);
  requireInRange("laser range_noise", range_noise, 0.0, range / 3);
}

void SensorModel::validate(Connectivity connectivity) const {
  if (shape == SensorShape::Laser) {
    laser.validate();  // the contact ring covers every motion neighbourhood
    return;
  }
  requireInRange("sensor radius r", radius, 1, 64);
  // A circle of radius 1 misses the diagonal neighbours (distance sqrt 2).
  if (connectivity == Connectivity::Eight && shape == SensorShape::Circle && radius < 2) {
    throw ParameterError("sensor radius r", std::to_string(radius),
                         "r >= 2 for a circular sensor with 8-connected motion, so that every "
                         "cell the agent can step to is seen first");
  }
}

namespace {

// The cells a beam from the centre of cell (0, 0) along angle `theta` passes
// through, with the distance at which it enters each, up to `reach` [cells]
// (grid traversal of Amanatides and Woo). On a tie (a corner) x steps first.
void castBeam(double theta, double reach, std::vector<Cell>& cells, std::vector<float>& entry) {
  const double dx = std::cos(theta);
  const double dy = std::sin(theta);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  constexpr double kTiny = 1e-12;
  const int sx = dx > 0 ? 1 : -1;
  const int sy = dy > 0 ? 1 : -1;
  const double step_x = std::abs(dx) > kTiny ? 1 / std::abs(dx) : kInf;
  const double step_y = std::abs(dy) > kTiny ? 1 / std::abs(dy) : kInf;
  double next_x = 0.5 * step_x;  // the centre is half a cell from every side
  double next_y = 0.5 * step_y;
  Cell c{0, 0};
  while (true) {
    double t = 0;
    if (next_x <= next_y + 1e-9) {  // x first on (near) ties
      t = next_x;
      c.x += sx;
      next_x += step_x;
    } else {
      t = next_y;
      c.y += sy;
      next_y += step_y;
    }
    if (t > reach) return;
    cells.push_back(c);
    entry.push_back(static_cast<float>(t));
  }
}

}  // namespace

Footprint::Footprint(const SensorModel& model) : model_(model) {
  if (model.shape == SensorShape::Laser) {
    const LaserParams& l = model.laser;
    const double reach = l.range + 3 * l.range_noise;
    const int r = static_cast<int>(std::ceil(reach));
    for (int dy = -r; dy <= r; ++dy) {
      for (int dx = -r; dx <= r; ++dx) offsets_.push_back({dx, dy});
    }
    rays_.resize(9);
    std::vector<Cell> cells;
    std::vector<float> entry;
    for (int hy = -1; hy <= 1; ++hy) {
      for (int hx = -1; hx <= 1; ++hx) {
        if (hx == 0 && hy == 0) continue;
        Rays& rays = rays_[headingIndex({hx, hy})];
        const double heading = std::atan2(static_cast<double>(hy), static_cast<double>(hx));
        const double fov = l.fov * std::numbers::pi / 180;
        for (int b = 0; b < l.beams; ++b) {
          rays.begin.push_back(static_cast<std::uint32_t>(rays.cells.size()));
          const double theta = heading - fov / 2 + fov * (b + 0.5) / l.beams;
          cells.clear();
          entry.clear();
          castBeam(theta, reach, cells, entry);
          for (std::size_t i = 0; i < cells.size(); ++i) rays.cells.push_back({cells[i], entry[i]});
        }
        rays.begin.push_back(static_cast<std::uint32_t>(rays.cells.size()));
      }
    }
    return;
  }
  const int r = model.radius;
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      if (model.shape == SensorShape::Circle && dx * dx + dy * dy > r * r) continue;
      offsets_.push_back({dx, dy});
    }
  }
}

double Footprint::beamRange(Cell agent, std::size_t heading, std::size_t beam) const noexcept {
  const LaserParams& l = model_.laser;
  std::uint64_t h = deriveSeed(l.noise_seed, static_cast<std::uint32_t>(agent.x));
  h = deriveSeed(h, static_cast<std::uint32_t>(agent.y));
  h = deriveSeed(h, heading * 65536 + beam);
  // Box-Muller from two 32-bit uniforms in (0, 1).
  const double u1 = (static_cast<double>(h >> 32) + 0.5) / 4294967296.0;
  const double u2 = (static_cast<double>(h & 0xffffffffULL) + 0.5) / 4294967296.0;
  const double z = std::sqrt(-2 * std::log(u1)) * std::cos(2 * std::numbers::pi * u2);
  return l.range + l.range_noise * std::clamp(z, -3.0, 3.0);
}

}  // namespace scout
