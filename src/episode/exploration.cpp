#include "scout/episode/exploration.hpp"

#include <cstdlib>

namespace scout {
namespace {

bool isPlainSquare(const Footprint& footprint) {
  return footprint.model().shape == SensorShape::Square && !footprint.model().castsRays();
}

}  // namespace

Exploration::Exploration(const OccupancyGrid& map, const CoverageTarget& target,
                         const Footprint& footprint, Cell agent)
    : map_(map),
      target_(target),
      footprint_(footprint),
      belief_(map.width(), map.height()),
      agent_(agent),
      square_edges_(isPlainSquare(footprint)) {
  scanHere();
}

Exploration::Exploration(const OccupancyGrid& map, const CoverageTarget& target,
                         const Footprint& footprint, const Belief& belief, Cell agent)
    : map_(map),
      target_(target),
      footprint_(footprint),
      belief_(belief),
      agent_(agent),
      covered_(coveredCount(belief.mask(), target)),
      square_edges_(isPlainSquare(footprint)) {
  for (std::size_t i = 0; i < map.size(); ++i) {
    covered_free_ += belief.mask()[i] & target.coverable[i] & (map[i] == CellState::Free);
  }
}

void Exploration::scanHere() {
  const auto count = [this](Cell c) {
    const std::uint8_t in_c = target_.coverable(c);
    covered_ += in_c;
    covered_free_ += in_c & (map_(c) == CellState::Free);
  };
  const bool unit_step = std::abs(heading_.x) <= 1 && std::abs(heading_.y) <= 1 &&
                         (heading_.x != 0 || heading_.y != 0);
  if (square_explored_ && steps_ > 0 && unit_step) {
    belief_.scanSquareEdge(map_, agent_, heading_, footprint_.model().radius, count);
    return;
  }
  belief_.scan(map_, agent_, heading_, footprint_, count);
  square_explored_ = square_edges_;
}

}  // namespace scout
