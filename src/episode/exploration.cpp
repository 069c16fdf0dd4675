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
      covered_(coveredCount(belief.mask(), target)) {}

void Exploration::scanHere() {
  belief_.scan(map_, agent_, heading_, footprint_,
               [this](Cell c) { covered_ += target_.coverable(c); });
}

}  // namespace scout
