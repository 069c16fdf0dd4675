#include "scout/frontier/frontier.hpp"

namespace scout {
namespace {

// Mask value with the padding rule: outside the grid counts as explored.
inline int maskAt(const Mask& mask, int x, int y) {
  if (x < 0 || y < 0 || x >= mask.width() || y >= mask.height()) return 1;
  return mask[static_cast<std::size_t>(y) * static_cast<std::size_t>(mask.width()) +
              static_cast<std::size_t>(x)];
}

}  // namespace

void sobelFrontier(const Mask& mask, const Grid<CellState>& known, Cell agent,
                   std::vector<Cell>& out) {
  const int w = mask.width();
  const int h = mask.height();
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::size_t i =
          static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x);
      if (!mask[i] || known[i] != CellState::Free) continue;
      if (x == agent.x && y == agent.y) continue;
      const int a = maskAt(mask, x - 1, y - 1), b = maskAt(mask, x, y - 1),
                c = maskAt(mask, x + 1, y - 1);
      const int d = maskAt(mask, x - 1, y), f = maskAt(mask, x + 1, y);
      const int g = maskAt(mask, x - 1, y + 1), hh = maskAt(mask, x, y + 1),
                k = maskAt(mask, x + 1, y + 1);
      const int gx = (c + 2 * f + k) - (a + 2 * d + g);
      const int gy = (g + 2 * hh + k) - (a + 2 * b + c);
      if (gx != 0 || gy != 0) out.push_back({x, y});
    }
  }
}

void plainFrontier(const Mask& mask, const Grid<CellState>& known, Cell agent,
                   std::vector<Cell>& out) {
  const int w = mask.width();
  const int h = mask.height();
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const Cell cell{x, y};
      if (!mask(cell) || known(cell) != CellState::Free || cell == agent) continue;
      bool open = false;
      for (int dy = -1; dy <= 1 && !open; ++dy)
        for (int dx = -1; dx <= 1 && !open; ++dx) open = maskAt(mask, x + dx, y + dy) == 0;
      if (open) out.push_back(cell);
    }
  }
}

}  // namespace scout
