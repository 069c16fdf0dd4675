#pragma once
/// H3: a model of the expected future return of a candidate. The learned
/// network is one implementation; tests use doubles.

#include <memory>
#include <span>
#include <string>

#include "scout/heuristic/candidate.hpp"
#include "scout/world/belief.hpp"
#include "scout/world/sensor.hpp"

namespace scout {

class FutureReturnModel {
 public:
  virtual ~FutureReturnModel() = default;
  [[nodiscard]] virtual std::string name() const = 0;
  /// Writes H3 for every candidate (all of one decision, in one batch). Each
  /// candidate's temp_mask is the belief's mask plus its newly_explored cells.
  virtual void predict(const Belief& belief, std::span<const Candidate> candidates,
                       std::span<double> h3) = 0;
  /// The sensor of the planner that asks (FrontierPlanner calls it once, before
  /// any predict): models whose inputs are normalised by it keep what they
  /// need. The default ignores it.
  virtual void setSensor(const SensorModel& /*sensor*/) {}
};

}  // namespace scout
