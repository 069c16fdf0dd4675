#include "scout/search/path.hpp"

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

}  // namespace scout::search
