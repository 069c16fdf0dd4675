#include "scout/search/path.hpp"

#include "scout/grid/motion.hpp"

namespace scout::search {

const char* toString(SearchStatus status) noexcept {
  switch (status) {
    case SearchStatus::Found:
      return "found";
    case SearchStatus::NoPath:
      return "no path";
    case SearchStatus::StartBlocked:
      return "start blocked";
    case SearchStatus::GoalBlocked:
      return "goal blocked";
  }
  return "unknown status";
}

double pathLength(Cell from, const std::vector<Cell>& path) noexcept {
  std::int64_t cardinal = 0;
  std::int64_t diagonal = 0;
  for (const Cell step : path) {
    const Cell d = step - from;
    (d.x != 0 && d.y != 0 ? diagonal : cardinal) += 1;
    from = step;
  }
  return static_cast<double>(cardinal) + kSqrt2 * static_cast<double>(diagonal);
}

}  // namespace scout::search
