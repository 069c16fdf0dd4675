#pragma once
/// Frontier cells: where the explored free space meets the unexplored.

#include <vector>

#include "scout/grid/grid.hpp"

namespace scout {

/// The paper's frontier: E = Sobel gradient magnitude of the mask (the literal
/// 3 x 3 kernels on the mask padded with explored cells); frontier cells are the
/// cells with E > 0 that are explored and known free, the agent's cell excluded.
/// Appends them to `out` in row-major order.
void sobelFrontier(const Mask& mask, const Grid<CellState>& known, Cell agent,
                   std::vector<Cell>& out);

/// The plain frontier, used when Sobel responses cancel out: explored free cells
/// with an unexplored 8-neighbour, the agent's cell excluded; row-major order.
void plainFrontier(const Mask& mask, const Grid<CellState>& known, Cell agent,
                   std::vector<Cell>& out);

}  // namespace scout
