#include "scout/planner/nearest_frontier.hpp"

#include <algorithm>
#include <utility>

#include "scout/frontier/frontier.hpp"
#include "scout/search/passability.hpp"

namespace scout {
namespace {

long squaredDistance(Cell p, Cell a) {
  return static_cast<long>(p.x - a.x) * (p.x - a.x) + static_cast<long>(p.y - a.y) * (p.y - a.y);
}

}  // namespace

NearestFrontierPlanner::NearestFrontierPlanner(Connectivity connectivity, bool reference)
    : reference_(reference),
      search_(search::SearchOptions{connectivity}),
      nearest_(search::SearchOptions{connectivity}) {}

void NearestFrontierPlanner::decide(const PlanningContext& context, Decision& decision) {
  if (reference_) {
    decideReference(context, decision);
    return;
  }
  decision.clear();
  const Belief& belief = context.belief;
  const Cell a = context.agent;
  tracker_.update(belief);
  tracker_.collect(a, decision.frontier);
  if (decision.frontier.empty()) {
    plainFrontier(belief.mask(), belief.map(), a, decision.frontier);
    decision.fallback = !decision.frontier.empty();
  }
  if (decision.frontier.empty()) {
    decision.candidates.clear();
    return;
  }
  decision.expansions = nearest_.run(passable_.update(belief), a, decision.frontier);
  const std::vector<Cell>& nearest = nearest_.nearest();
  if (nearest.empty()) {
    decision.candidates.clear();
    return;
  }
  // The reference's tie rule made explicit, as it must not depend on the order
  // the frontier was collected in: among the cells at the nearest path length,
  // the smaller squared Euclidean distance, then the row-major index.
  const long width = belief.width();
  const auto key = [a, width](Cell p) {
    return std::pair{squaredDistance(p, a), static_cast<long>(p.y) * width + p.x};
  };
  Cell best = nearest.front();
  for (const Cell p : nearest) {
    if (key(p) < key(best)) best = p;
  }
  // Candidate 0 is overwritten in place, which keeps its path buffer.
  decision.candidates.resize(1);
  Candidate& c = decision.candidates.front();
  c.point = best;
  c.reachable = true;
  c.path.clear();
  c.newly_explored.clear();
  c.h1 = 0;
  c.h2 = nearest_.distance(best);
  c.h3 = 0;
  c.h4 = 0;
  c.score = -c.h2;
  nearest_.appendPath(best, c.path);
  decision.sampled.push_back(best);
  decision.chosen = 0;
}

void NearestFrontierPlanner::decideReference(const PlanningContext& context, Decision& decision) {
  decision.clear();
  decision.candidates.clear();
  const Belief& belief = context.belief;
  sobelFrontier(belief.mask(), belief.map(), context.agent, decision.frontier);
  if (decision.frontier.empty()) {
    plainFrontier(belief.mask(), belief.map(), context.agent, decision.frontier);
    decision.fallback = !decision.frontier.empty();
  }
  if (decision.frontier.empty()) return;
  const Cell a = context.agent;
  std::stable_sort(decision.frontier.begin(), decision.frontier.end(),
                   [a](Cell p, Cell q) { return squaredDistance(p, a) < squaredDistance(q, a); });
  reference_passable_ = search::makePassability(belief.map(), search::UnknownPolicy::Free);
  decision.expansions = search_.run(reference_passable_, a, decision.frontier);
  int best = -1;
  for (std::size_t i = 0; i < decision.frontier.size(); ++i) {
    const double length = search_.length(i);
    if (length < 0) continue;
    if (best < 0 || length < search_.length(static_cast<std::size_t>(best)) - 1e-9) {
      best = static_cast<int>(i);
    }
  }
  if (best < 0) return;
  Candidate& c = decision.candidates.emplace_back();
  c.point = decision.frontier[static_cast<std::size_t>(best)];
  c.reachable = true;
  c.h2 = search_.length(static_cast<std::size_t>(best));
  c.score = -c.h2;
  search_.appendPath(c.point, c.path);
  decision.sampled = {c.point};
  decision.chosen = 0;
}

}  // namespace scout
