#pragma once
/// The start-cell rule: a uniformly random free cell of the largest 4-connected
/// free component, drawn from a seed.

#include <cstdint>
#include <optional>

#include "scout/core/seed_rules.hpp"
#include "scout/grid/grid.hpp"

namespace scout {

/// Start cell drawn from `seed`; a map with seed S starts at
/// drawStartCell(map, startCellSeed(S)) (core/seed_rules.hpp) in `scout run`,
/// experiments and datasets alike. std::nullopt when the map has no free cell.
/// Among equally large components the one whose first cell comes first in
/// row-major order is used; its cells are drawn from in row-major order.
std::optional<Cell> drawStartCell(const OccupancyGrid& truth, std::uint64_t seed);

}  // namespace scout
