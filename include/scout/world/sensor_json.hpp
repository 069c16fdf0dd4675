#pragma once
/// A sensor's parameters as JSON, the one form the records use (experiment job
/// parameters, run summaries). Header-only, so scout::core itself needs no JSON
/// library; include it where nlohmann-json is.

#include <nlohmann/json.hpp>
#include <string>

#include "scout/world/sensor.hpp"

namespace scout {

/// Square and circle: {"sensor", "radius", "occlusion"} (the keys of the jobs
/// made before the laser existed, so their fingerprints stay the same). Laser:
/// {"sensor": "laser", "range", "fov", "beams"}, and "range_noise" and
/// "noise_seed" (a string) only when the noise is on.
inline nlohmann::ordered_json sensorJson(const SensorModel& sensor) {
  nlohmann::ordered_json j;
  j["sensor"] = toString(sensor.shape);
  if (sensor.shape != SensorShape::Laser) {
    j["radius"] = sensor.radius;
    j["occlusion"] = sensor.occlusion;
    return j;
  }
  const LaserParams& l = sensor.laser;
  j["range"] = l.range;
  j["fov"] = l.fov;
  j["beams"] = l.beams;
  if (l.range_noise > 0) {
    j["range_noise"] = l.range_noise;
    j["noise_seed"] = std::to_string(l.noise_seed);
  }
  return j;
}

}  // namespace scout
