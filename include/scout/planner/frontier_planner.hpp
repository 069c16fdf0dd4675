#pragma once
/// Algorithm 1 of the paper: Sobel frontier, N / k sampling, one evaluation of
/// the sampled points with H = alpha*H1 - beta*H2 + gamma*H3 + delta*H4, argmax.
/// The cost-utility and maximum-gain baselines are this planner with other
/// weights.

#include <memory>
#include <optional>
#include <string>

#include "scout/frontier/frontier_tracker.hpp"
#include "scout/frontier/sampling.hpp"
#include "scout/heuristic/evaluator.hpp"
#include "scout/planner/planner.hpp"

namespace scout {

struct FrontierPlannerParams {
  EvaluatorParams evaluator;
  SamplingParams sampling;
  /// Evaluate with the reference (per-candidate A*, full copies) instead of the
  /// fast evaluator: the same decisions, slower; for tests and checks.
  bool reference = false;
  void validate() const;
};

class FrontierPlanner final : public Planner {
 public:
  /// `h3` may be null when gamma is 0; it must outlive the planner.
  FrontierPlanner(std::string name, const FrontierPlannerParams& params, const SensorModel& sensor,
                  FutureReturnModel* h3 = nullptr);

  [[nodiscard]] std::string name() const override { return name_; }
  using Planner::decide;
  void decide(const PlanningContext& context, Decision& out) override;
  [[nodiscard]] const FrontierPlannerParams& params() const noexcept { return params_; }

 private:
  int evaluate(const PlanningContext& context, std::span<const Cell> points,
               std::vector<Candidate>& out);
  // SamplingParams::with_nearest: appends the nearest frontier's choice.
  void addNearestChoice(const PlanningContext& context, std::vector<Cell>& points);

  std::string name_;
  FrontierPlannerParams params_;
  Footprint footprint_;
  FutureReturnModel* h3_;
  CandidateEvaluator evaluator_;
  FrontierTracker tracker_;
  std::vector<Cell> frontier_;
  std::optional<Rng> rng_before_;     // the episode's RNG before this decision's draws
  std::unique_ptr<Planner> nearest_;  // with_nearest only
  Decision nearest_decision_;
};

}  // namespace scout
