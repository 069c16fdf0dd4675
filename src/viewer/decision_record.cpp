#include "scout/viewer/decision_record.hpp"

namespace scout::viewer {

const std::vector<Cell>& DecisionRecord::chosenPath() const noexcept {
  static const std::vector<Cell> kNone;
  return chosen < 0 ? kNone : candidates[static_cast<std::size_t>(chosen)].path;
}

DecisionRecord recordDecision(const Decision& decision, Cell agent, std::int64_t step) {
  DecisionRecord r;
  r.step = step;
  r.agent = agent;
  r.frontier = decision.frontier;
  r.sampled = decision.sampled;
  r.chosen = decision.chosen;
  r.fallback = decision.fallback;
  r.exhaustive = decision.exhaustive;
  r.candidates.reserve(decision.candidates.size());
  for (const Candidate& c : decision.candidates) {
    r.candidates.push_back(CandidateRecord{c.point, c.path, c.h1, c.h2, c.h3, c.h4, c.score});
  }
  return r;
}

}  // namespace scout::viewer
