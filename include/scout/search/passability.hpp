#pragma once
/// Building the passability grid a search runs on.

#include <cstdint>

#include "scout/grid/grid.hpp"
#include "scout/search/path.hpp"

namespace scout::search {

/// How a search treats Unknown cells.
enum class UnknownPolicy : std::uint8_t { Free, Blocked };

/// 1 where the cell is Free (or Unknown, when the policy says Free), else 0.
PassabilityGrid makePassability(const Grid<CellState>& cells,
                                UnknownPolicy unknown = UnknownPolicy::Free);

}  // namespace scout::search
