#pragma once
/// A planner's parameters as JSON, the one form every record uses: experiment
/// job parameters (and so the fingerprints of every results database), run
/// summaries (summary.json) and the TOML a config is written back as.
/// Header-only, so scout::core itself needs no JSON library; include it where
/// nlohmann-json is.
///
/// Keys, in order: name; for "explore-lite" potential_scale, gain_scale,
/// min_frontier_size, resolution and nothing else; for every other planner but
/// "nearest": alpha, beta, gamma, delta, N, k, filter_mask, filter_sizes,
/// filter_thresholds, then filter_combine, filter_set, filter_counts and
/// filter_compare only where they differ from the default reading (so jobs
/// made before those options keep their params), reference; for "bound" and
/// "rollout" a "lookahead" object (base, horizon, seeds, and for "rollout"
/// samples, prior, budget_ms; with base "explore-lite" its four keys after
/// those). Worker threads are left out: choices do not depend on them. The
/// model is the caller's to add (its file, or its name and hash).

#include <nlohmann/json.hpp>

#include "scout/planner/planner_registry.hpp"

namespace scout {

inline void exploreLiteJson(const ExploreLiteParams& e, nlohmann::ordered_json& j) {
  j["potential_scale"] = e.potential_scale;
  j["gain_scale"] = e.gain_scale;
  j["min_frontier_size"] = e.min_frontier_size;
  j["resolution"] = e.resolution;
}

inline nlohmann::ordered_json lookaheadJson(const PlannerConfig& c) {
  const LookaheadParams& l = c.lookahead;
  nlohmann::ordered_json j;
  j["base"] = l.base;
  j["horizon"] = l.horizon;
  j["seeds"] = l.seeds;
  if (c.traits().samples_prior_maps) {
    j["samples"] = l.samples;
    j["prior"] = l.prior;
    j["budget_ms"] = l.budget_ms;
  }
  if (c.usesExploreLiteParams()) exploreLiteJson(c.explore_lite, j);
  return j;
}

inline nlohmann::ordered_json plannerConfigJson(const PlannerConfig& c) {
  nlohmann::ordered_json j;
  j["name"] = c.name;
  if (c.traits().params == PlannerParamBlock::ExploreLite) exploreLiteJson(c.explore_lite, j);
  if (!c.usesFrontierParams()) return j;
  const EvaluatorParams& e = c.frontier.evaluator;
  j["alpha"] = e.weights.alpha;
  j["beta"] = e.weights.beta;
  j["gamma"] = e.weights.gamma;
  j["delta"] = e.weights.delta;
  j["N"] = c.frontier.sampling.n;
  j["k"] = c.frontier.sampling.k;
  // Only when set, so that the planners made before the key keep their jobs.
  if (c.frontier.sampling.with_nearest) j["with_nearest"] = true;
  j["filter_mask"] = toString(e.filter_mask);
  j["filter_sizes"] = e.filters.sizes;
  j["filter_thresholds"] = e.filters.thresholds;
  const PocketFilterParams defaults;
  if (e.filters.combine != defaults.combine) j["filter_combine"] = toString(e.filters.combine);
  if (e.filters.set != defaults.set) j["filter_set"] = toString(e.filters.set);
  if (e.filters.counts != defaults.counts) j["filter_counts"] = toString(e.filters.counts);
  if (e.filters.compare != defaults.compare) j["filter_compare"] = toString(e.filters.compare);
  j["reference"] = c.frontier.reference;
  if (c.isLookahead()) j["lookahead"] = lookaheadJson(c);
  return j;
}

}  // namespace scout
