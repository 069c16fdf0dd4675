#pragma once
/// The optimum's parameters and results as JSON (optimum.json of `scout
/// optimum`). Header-only, so the optimum library itself needs no JSON library.

#include <nlohmann/json.hpp>

#include "scout/optimum/optimum.hpp"
#include "scout/world/sensor_json.hpp"

namespace scout::optimum {

inline nlohmann::ordered_json upperBoundParamsJson(const UpperBoundParams& p) {
  return {
      {"exponents", p.exponents}, {"time_limit_s", p.time_limit_s}, {"max_rounds", p.max_rounds}};
}

inline nlohmann::ordered_json lpBoundParamsJson(const LpBoundParams& p) {
  return {{"time_limit_s", p.time_limit_s}, {"max_nonzeros", p.max_nonzeros}};
}

inline nlohmann::ordered_json lowerBoundParamsJson(const LowerBoundParams& p) {
  return {{"lp", p.lp},
          {"lp_params", lpBoundParamsJson(p.lp_params)},
          {"max_witnesses", p.max_witnesses}};
}

inline nlohmann::ordered_json exactParamsJson(const ExactParams& p) {
  return {{"max_states", p.max_states}};
}

inline nlohmann::ordered_json optimumParamsJson(const OptimumParams& p) {
  nlohmann::ordered_json j;
  j["sensor"] = sensorJson(p.sensor);
  j["connectivity"] = static_cast<int>(p.connectivity);
  j["done_unexplored"] = p.done_unexplored;
  j["upper"] = upperBoundParamsJson(p.upper);
  j["lower"] = lowerBoundParamsJson(p.lower);
  j["exact"] = p.exact;
  j["exact_params"] = exactParamsJson(p.exact_params);
  return j;
}

inline nlohmann::ordered_json walkJson(const std::vector<Cell>& walk) {
  nlohmann::ordered_json cells = nlohmann::ordered_json::array();
  for (const Cell c : walk) cells.push_back({c.x, c.y});
  return cells;
}

inline nlohmann::ordered_json lowerBoundJson(const LowerBound& lb) {
  return {{"steps", lb.steps},
          {"farthest", lb.farthest},
          {"area", lb.area},
          {"region_tree", lb.region_tree},
          {"witnesses", lb.witnesses},
          {"lp",
           {{"status", toString(lb.lp.status)},
            {"value", lb.lp.value},
            {"steps", lb.lp.steps},
            {"columns", lb.lp.columns},
            {"rows", lb.lp.rows},
            {"nonzeros", lb.lp.nonzeros},
            {"time_s", lb.lp.time_s}}},
          {"combinatorial_time_s", lb.combinatorial_time_s},
          {"time_s", lb.time_s}};
}

inline nlohmann::ordered_json upperBoundJson(const UpperBound& ub) {
  return {{"status", toString(ub.status)},
          {"steps", ub.steps},
          {"travel", ub.travel},
          {"viewpoints", ub.viewpoints},
          {"greedy_steps", ub.greedy_steps},
          {"best_exponent", ub.best_exponent},
          {"fixes", ub.fixes},
          {"time_s", ub.time_s},
          {"walk", walkJson(ub.walk)}};
}

inline nlohmann::ordered_json exactJson(const ExactResult& e) {
  return {{"status", toString(e.status)},
          {"steps", e.steps},
          {"states", e.states},
          {"time_s", e.time_s},
          {"walk", walkJson(e.walk)}};
}

/// {"feasible", "coverable", "reachable", "lb", "ub", "gap", "exact"?, times}.
inline nlohmann::ordered_json optimumResultJson(const OptimumResult& r) {
  nlohmann::ordered_json j;
  j["feasible"] = r.feasible;
  j["coverable"] = r.coverable;
  j["reachable"] = r.reachable;
  j["lb"] = r.lower.steps;
  j["ub"] = r.upper.steps;
  j["gap"] = r.gap();
  // Every step is at least 1 cell long, so LB bounds the travel distance too.
  j["travel_lb"] = r.lower.steps;
  j["travel_ub"] = r.upper.travel;
  j["lower"] = lowerBoundJson(r.lower);
  j["upper"] = upperBoundJson(r.upper);
  if (r.exact) j["exact"] = exactJson(*r.exact);
  j["problem_time_s"] = r.problem_time_s;
  j["time_s"] = r.time_s;
  return j;
}

}  // namespace scout::optimum
