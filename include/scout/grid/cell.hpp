#pragma once
/// Small vocabulary types shared by every module.

#include <cstdint>
#include <functional>
#include <ostream>

namespace scout {

/// A grid cell. x = column, y = row, (0, 0) top-left [cells].
struct Cell {
  int x = 0;
  int y = 0;
  friend constexpr bool operator==(Cell a, Cell b) noexcept { return a.x == b.x && a.y == b.y; }
  friend constexpr Cell operator+(Cell a, Cell b) noexcept { return {a.x + b.x, a.y + b.y}; }
  friend constexpr Cell operator-(Cell a, Cell b) noexcept { return {a.x - b.x, a.y - b.y}; }
  friend std::ostream& operator<<(std::ostream& os, Cell c) {
    return os << '(' << c.x << ", " << c.y << ')';
  }
};

/// State of a cell in a truth map (Free / Occupied) or in the agent's map
/// (Unknown until explored).
enum class CellState : std::uint8_t { Unknown = 0, Free = 1, Occupied = 2 };

/// Motion model: 4-connected, or 8-connected without corner cutting.
enum class Connectivity : std::uint8_t { Four = 4, Eight = 8 };

}  // namespace scout

template <>
struct std::hash<scout::Cell> {
  std::size_t operator()(scout::Cell c) const noexcept {
    return std::hash<std::uint64_t>{}(
        (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.x)) << 32) |
        static_cast<std::uint32_t>(c.y));
  }
};
