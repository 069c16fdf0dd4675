#include "scout/world/sensor.hpp"

#include "scout/core/error.hpp"

namespace scout {

const char* toString(SensorShape shape) noexcept {
  return shape == SensorShape::Square ? "square" : "circle";
}

SensorShape parseSensorShape(const std::string& name) {
  if (name == "square") return SensorShape::Square;
  if (name == "circle") return SensorShape::Circle;
  throw ParameterError("sensor", name, "one of: square, circle");
}

void SensorModel::validate(Connectivity connectivity) const {
  requireInRange("sensor radius r", radius, 1, 64);
  // A circle of radius 1 misses the diagonal neighbours (distance sqrt 2).
  if (connectivity == Connectivity::Eight && shape == SensorShape::Circle && radius < 2) {
    throw ParameterError("sensor radius r", std::to_string(radius),
                         "r >= 2 for a circular sensor with 8-connected motion, so that every "
                         "cell the agent can step to is seen first");
  }
}

Footprint::Footprint(const SensorModel& model) : model_(model) {
  const int r = model.radius;
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      if (model.shape == SensorShape::Circle && dx * dx + dy * dy > r * r) continue;
      offsets_.push_back({dx, dy});
    }
  }
}

}  // namespace scout
