#pragma once
/// A value-semantic, row-major 2-D grid: index = y * width + x.

#include <algorithm>
#include <cassert>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "scout/grid/cell.hpp"

namespace scout {

template <typename T>
class Grid {
 public:
  using value_type = T;

  Grid() = default;
  /// A width x height grid filled with `fill`. Throws std::invalid_argument on a
  /// negative size.
  Grid(int width, int height, T fill = T{}) : width_(width), height_(height) {
    if (width < 0 || height < 0) {
      throw std::invalid_argument("Grid: negative size " + std::to_string(width) + " x " +
                                  std::to_string(height));
    }
    cells_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), fill);
  }

  [[nodiscard]] int width() const noexcept { return width_; }
  [[nodiscard]] int height() const noexcept { return height_; }
  [[nodiscard]] std::size_t size() const noexcept { return cells_.size(); }
  [[nodiscard]] bool empty() const noexcept { return cells_.empty(); }

  [[nodiscard]] bool contains(Cell c) const noexcept {
    return c.x >= 0 && c.y >= 0 && c.x < width_ && c.y < height_;
  }
  [[nodiscard]] std::size_t index(Cell c) const noexcept {
    return static_cast<std::size_t>(c.y) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(c.x);
  }
  [[nodiscard]] Cell cell(std::size_t index) const noexcept {
    return {static_cast<int>(index % static_cast<std::size_t>(width_)),
            static_cast<int>(index / static_cast<std::size_t>(width_))};
  }

  /// Unchecked access (asserted in debug builds).
  T& operator()(Cell c) noexcept {
    assert(contains(c));
    return cells_[index(c)];
  }
  const T& operator()(Cell c) const noexcept {
    assert(contains(c));
    return cells_[index(c)];
  }
  T& operator[](std::size_t i) noexcept {
    assert(i < cells_.size());
    return cells_[i];
  }
  const T& operator[](std::size_t i) const noexcept {
    assert(i < cells_.size());
    return cells_[i];
  }

  /// Checked access: throws std::out_of_range outside the grid.
  T& at(Cell c) {
    checkContains(c);
    return cells_[index(c)];
  }
  const T& at(Cell c) const {
    checkContains(c);
    return cells_[index(c)];
  }

  void fill(T value) { std::fill(cells_.begin(), cells_.end(), value); }

  T* data() noexcept { return cells_.data(); }
  const T* data() const noexcept { return cells_.data(); }
  auto begin() noexcept { return cells_.begin(); }
  auto end() noexcept { return cells_.end(); }
  auto begin() const noexcept { return cells_.begin(); }
  auto end() const noexcept { return cells_.end(); }
  [[nodiscard]] const std::vector<T>& values() const noexcept { return cells_; }

  friend bool operator==(const Grid& a, const Grid& b) {
    return a.width_ == b.width_ && a.height_ == b.height_ && a.cells_ == b.cells_;
  }

 private:
  void checkContains(Cell c) const {
    if (!contains(c)) {
      throw std::out_of_range("Grid: cell (" + std::to_string(c.x) + ", " + std::to_string(c.y) +
                              ") outside " + std::to_string(width_) + " x " +
                              std::to_string(height_));
    }
  }

  int width_ = 0;
  int height_ = 0;
  std::vector<T> cells_;
};

/// A truth map: every cell Free or Occupied.
using OccupancyGrid = Grid<CellState>;
/// A 0/1 mask (1 = set). uint8_t rather than bool: std::vector<bool> is slow.
using Mask = Grid<std::uint8_t>;

}  // namespace scout
