#include "scout/planner/nearest_frontier.hpp"

#include <algorithm>

#include "scout/frontier/frontier.hpp"
#include "scout/search/passability.hpp"

namespace scout {

NearestFrontierPlanner::NearestFrontierPlanner(Connectivity connectivity)
    : search_(search::SearchOptions{connectivity}) {}

void NearestFrontierPlanner::decide(const PlanningContext& context, Decision& decision) {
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
  std::stable_sort(decision.frontier.begin(), decision.frontier.end(), [a](Cell p, Cell q) {
    const long dp =
        static_cast<long>(p.x - a.x) * (p.x - a.x) + static_cast<long>(p.y - a.y) * (p.y - a.y);
    const long dq =
        static_cast<long>(q.x - a.x) * (q.x - a.x) + static_cast<long>(q.y - a.y) * (q.y - a.y);
    return dp < dq;
  });
  passable_ = search::makePassability(belief.map(), search::UnknownPolicy::Free);
  decision.expansions = search_.run(passable_, a, decision.frontier);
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
