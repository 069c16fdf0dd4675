#include "scout/viewer/decision_record.hpp"

#include <algorithm>
#include <iterator>
#include <span>

#include "scout/viewer/replay_document.hpp"

namespace scout::viewer {

DecisionRecord DecisionRecorder::record(const Decision& decision, Cell agent, std::int64_t step,
                                        int width) {
  DecisionRecord r;
  r.step = step;
  r.agent = agent;
  std::vector<std::uint32_t> frontier;
  frontier.reserve(decision.frontier.size());
  for (const Cell c : decision.frontier) {
    frontier.push_back(static_cast<std::uint32_t>(c.y) * static_cast<std::uint32_t>(width) +
                       static_cast<std::uint32_t>(c.x));
  }
  std::sort(frontier.begin(), frontier.end());
  frontier.erase(std::unique(frontier.begin(), frontier.end()), frontier.end());
  std::set_difference(frontier.begin(), frontier.end(), frontier_.begin(), frontier_.end(),
                      std::back_inserter(r.frontier_added));
  std::set_difference(frontier_.begin(), frontier_.end(), frontier.begin(), frontier.end(),
                      std::back_inserter(r.frontier_removed));
  frontier_ = std::move(frontier);
  r.sampled = decision.sampled;
  r.chosen = decision.chosen;
  r.fallback = decision.fallback;
  r.exhaustive = decision.exhaustive;
  r.candidates.reserve(decision.candidates.size());
  for (const Candidate& c : decision.candidates) {
    r.candidates.push_back(
        CandidateRecord{c.point, encodeMoves(agent, c.path), c.h1, c.h2, c.h3, c.h4, c.score});
  }
  if (const Candidate* best = decision.best()) r.chosen_path = best->path;
  return r;
}

}  // namespace scout::viewer
