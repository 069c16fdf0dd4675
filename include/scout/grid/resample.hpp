#pragma once
/// Resampling a map to coarser cells without opening walls.

#include "scout/grid/grid.hpp"

namespace scout {

/// Resamples `fine` (cells of `source_resolution`) to cells of `resolution`
/// (any unit, the same for both; resolution >= source_resolution). Coarse cell
/// (X, Y) covers [X R, (X + 1) R) x [Y R, (Y + 1) R) measured from the fine
/// grid's top-left corner, and the rule is: Occupied if any fine cell
/// overlapping it (with positive area) is Occupied, else Unknown if any is
/// Unknown, else Free. The last column and row may reach past the fine grid;
/// only the fine cells that exist count. So a coarse cell is Free only when
/// every fine cell under it is, and no two coarse free cells are 4-connected
/// unless the fine free cells under them are: conversion never opens a wall.
/// The result is ceil(W s / R) x ceil(H s / R). Throws ParameterError for
/// resolutions that are not finite and positive, for resolution <
/// source_resolution and for a result larger than 2^28 cells.
Grid<CellState> coarsen(const Grid<CellState>& fine, double source_resolution, double resolution);

}  // namespace scout
