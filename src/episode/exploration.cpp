#include "scout/episode/exploration.hpp"

namespace scout {

Exploration::Exploration(const OccupancyGrid& map, const CoverageTarget& target,
                         const Footprint& footprint, Cell agent)
    : map_(map),
      target_(target),
      footprint_(footprint),
      belief_(map.width(), map.height()),
      agent_(agent) {
  scanHere();
}

Exploration::Exploration(const OccupancyGrid& map, const CoverageTarget& target,
                         const Footprint& footprint, const Belief& belief, Cell agent)
    : map_(map),
      target_(target),
      footprint_(footprint),
      belief_(belief),
      agent_(agent),
      covered_(coveredCount(belief.mask(), target)) {
  for (std::size_t i = 0; i < map.size(); ++i) {
    covered_free_ += belief.mask()[i] & target.coverable[i] & (map[i] == CellState::Free);
  }
}

void Exploration::scanHere() {
  belief_.scan(map_, agent_, heading_, footprint_, [this](Cell c) {
    const std::uint8_t in_c = target_.coverable(c);
    covered_ += in_c;
    covered_free_ += in_c & (map_(c) == CellState::Free);
  });
}

}  // namespace scout
