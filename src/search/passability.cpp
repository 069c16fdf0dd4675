#include "scout/search/passability.hpp"

#include <cstddef>

namespace scout::search {

PassabilityGrid makePassability(const Grid<CellState>& cells, UnknownPolicy unknown) {
  PassabilityGrid passable(cells.width(), cells.height(), 0);
  const std::uint8_t unknown_value = unknown == UnknownPolicy::Free ? 1 : 0;
  const CellState* in = cells.data();
  std::uint8_t* out = passable.data();
  for (std::size_t i = 0; i < cells.size(); ++i) {
    // A table would be shorter, but an out-of-range CellState must read as blocked.
    switch (in[i]) {
      case CellState::Free:
        out[i] = 1;
        break;
      case CellState::Unknown:
        out[i] = unknown_value;
        break;
      default:
        out[i] = 0;
        break;
    }
  }
  return passable;
}

}  // namespace scout::search
