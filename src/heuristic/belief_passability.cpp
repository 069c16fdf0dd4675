#include "scout/heuristic/belief_passability.hpp"

namespace scout {

const search::PassabilityGrid& BeliefPassability::update(const Belief& belief) {
  const auto& log = belief.exploredLog();
  if (belief.identity() != identity_ || log.size() < log_position_ ||
      passable_.width() != belief.width() || passable_.height() != belief.height()) {
    passable_ = search::makePassability(belief.map(), search::UnknownPolicy::Free);
    identity_ = belief.identity();
    log_position_ = log.size();
    return passable_;
  }
  // makePassability's rule, for the cells explored since: free and unknown
  // pass, anything else blocks.
  const Grid<CellState>& known = belief.map();
  for (; log_position_ < log.size(); ++log_position_) {
    const std::uint32_t i = log[log_position_];
    passable_[i] = known[i] == CellState::Free || known[i] == CellState::Unknown ? 1 : 0;
  }
  return passable_;
}

}  // namespace scout
