#include "scout/world/belief.hpp"

#include <atomic>

namespace scout {

Belief::Belief(int width, int height)
    : mask_(width, height, 0), map_(width, height, CellState::Unknown), identity_(nextIdentity()) {
  log_.reserve(mask_.size());
}

Belief::Belief(const Belief& other)
    : mask_(other.mask_),
      map_(other.map_),
      explored_count_(other.explored_count_),
      log_(other.log_),
      identity_(nextIdentity()) {}

Belief& Belief::operator=(const Belief& other) {
  if (this != &other) {
    mask_ = other.mask_;
    map_ = other.map_;
    explored_count_ = other.explored_count_;
    log_ = other.log_;
    identity_ = nextIdentity();
  }
  return *this;
}

std::uint64_t Belief::nextIdentity() noexcept {
  static std::atomic<std::uint64_t> counter{0};
  return ++counter;
}

std::size_t predictScan(Mask& mask, const Grid<CellState>& known, Cell at, Cell heading,
                        const Footprint& footprint) {
  std::size_t fresh = 0;
  const auto blocked = [&known](Cell c) { return known(c) == CellState::Occupied; };
  footprint.forEachVisible(mask.width(), mask.height(), at, heading, blocked, [&](Cell c) {
    std::uint8_t& m = mask(c);
    fresh += m == 0;
    m = 1;
  });
  return fresh;
}

}  // namespace scout
