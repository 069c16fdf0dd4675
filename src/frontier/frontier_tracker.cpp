#include "scout/frontier/frontier_tracker.hpp"

#include <cstddef>
#include <cstdint>

namespace scout {
namespace {

inline int maskAt(const Mask& mask, int x, int y) {
  if (x < 0 || y < 0 || x >= mask.width() || y >= mask.height()) return 1;
  return mask(Cell{x, y});
}

// The Sobel test of sobelFrontier() for one cell (agent exclusion aside).
bool isSobelFrontier(const Belief& belief, Cell c) {
  if (!belief.explored(c) || belief.map()(c) != CellState::Free) return false;
  const Mask& m = belief.mask();
  const int x = c.x;
  const int y = c.y;
  if (x > 0 && y > 0 && x + 1 < m.width() && y + 1 < m.height()) {
    // Inside the border: the window without bounds tests.
    const auto w = static_cast<std::ptrdiff_t>(m.width());
    const std::uint8_t* p = m.data() + static_cast<std::ptrdiff_t>(y) * w + x;
    const int a = p[-w - 1], b = p[-w], cc = p[-w + 1], d = p[-1], f = p[1];
    const int g = p[w - 1], h = p[w], k = p[w + 1];
    return (cc + 2 * f + k) - (a + 2 * d + g) != 0 || (g + 2 * h + k) - (a + 2 * b + cc) != 0;
  }
  const int a = maskAt(m, x - 1, y - 1), b = maskAt(m, x, y - 1), cc = maskAt(m, x + 1, y - 1);
  const int d = maskAt(m, x - 1, y), f = maskAt(m, x + 1, y);
  const int g = maskAt(m, x - 1, y + 1), h = maskAt(m, x, y + 1), k = maskAt(m, x + 1, y + 1);
  const int gx = (cc + 2 * f + k) - (a + 2 * d + g);
  const int gy = (g + 2 * h + k) - (a + 2 * b + cc);
  return gx != 0 || gy != 0;
}

}  // namespace

void FrontierTracker::reset(const Belief& belief) {
  identity_ = belief.identity();
  log_position_ = 0;
  position_ = Grid<std::int32_t>(belief.width(), belief.height(), -1);
  queued_ = Grid<std::uint32_t>(belief.width(), belief.height(), 0);
  update_count_ = 0;
  cells_.clear();
}

void FrontierTracker::refresh(const Belief& belief, std::size_t index) {
  const bool now = isSobelFrontier(belief, position_.cell(index));
  std::int32_t& pos = position_[index];
  if (now && pos < 0) {
    pos = static_cast<std::int32_t>(cells_.size());
    cells_.push_back(static_cast<std::uint32_t>(index));
  } else if (!now && pos >= 0) {
    const std::uint32_t last = cells_.back();
    cells_[static_cast<std::size_t>(pos)] = last;
    position_[last] = pos;
    cells_.pop_back();
    pos = -1;
  }
}

void FrontierTracker::update(const Belief& belief) {
  const auto& log = belief.exploredLog();
  if (belief.identity() != identity_ || log.size() < log_position_ ||
      position_.width() != belief.width() || position_.height() != belief.height()) {
    reset(belief);
  }
  const int w = belief.width();
  const int h = belief.height();
  if (++update_count_ == 0) {  // wrapped: forget old marks once every 2^32 updates
    queued_.fill(0);
    update_count_ = 1;
  }
  dirty_.clear();
  for (; log_position_ < log.size(); ++log_position_) {
    const Cell c = position_.cell(log[log_position_]);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const Cell n{c.x + dx, c.y + dy};
        if (n.x < 0 || n.y < 0 || n.x >= w || n.y >= h) continue;
        const std::size_t i = position_.index(n);
        if (queued_[i] == update_count_) continue;
        queued_[i] = update_count_;
        dirty_.push_back(static_cast<std::uint32_t>(i));
      }
    }
  }
  for (const std::uint32_t i : dirty_) refresh(belief, i);
}

void FrontierTracker::collect(Cell agent, std::vector<Cell>& out) const {
  for (const std::uint32_t index : cells_) {
    const Cell c = position_.cell(index);
    if (!(c == agent)) out.push_back(c);
  }
}

}  // namespace scout
