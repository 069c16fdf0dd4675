#include "scout/grid/rooms_generator.hpp"

#include <vector>

#include "scout/core/error.hpp"
#include "scout/core/random.hpp"

namespace scout {

void RoomsParams::validate() const {
  requireInRange("width", width, 8, 16384);
  requireInRange("height", height, 8, 16384);
  requireInRange("min_room_size", min_room_size, 2, 1024);
  requireInRange("max_room_size", max_room_size, 2 * min_room_size + 1, 4096);
  requireInRange("door_width", door_width, 1, min_room_size);
}

namespace {

struct Region {
  int x0, y0, x1, y1;  // inclusive interior bounds
};

// A wall may end at a boundary cell only where that cell is wall (or outside):
// ending in a door's opening would block the door.
bool endsOnWall(const OccupancyGrid& grid, Cell end) {
  return !grid.contains(end) || grid(end) == CellState::Occupied;
}

class RoomsBuilder {
 public:
  RoomsBuilder(const RoomsParams& params, std::uint64_t seed)
      : params_(params), rng_(seed), grid_(params.width, params.height, CellState::Free) {}

  OccupancyGrid build() {
    for (int x = 0; x < params_.width; ++x) {
      grid_(Cell{x, 0}) = CellState::Occupied;
      grid_(Cell{x, params_.height - 1}) = CellState::Occupied;
    }
    for (int y = 0; y < params_.height; ++y) {
      grid_(Cell{0, y}) = CellState::Occupied;
      grid_(Cell{params_.width - 1, y}) = CellState::Occupied;
    }
    std::vector<Region> stack{{1, 1, params_.width - 2, params_.height - 2}};
    while (!stack.empty()) {
      const Region region = stack.back();
      stack.pop_back();
      split(region, stack);
    }
    return std::move(grid_);
  }

 private:
  // Splits the longer side of a too-large region with a wall that has a door,
  // pushing both halves; leaves rooms of acceptable size alone.
  void split(const Region& r, std::vector<Region>& stack) {
    const int w = r.x1 - r.x0 + 1;
    const int h = r.y1 - r.y0 + 1;
    const int min = params_.min_room_size;
    const bool vertical_ok = w > params_.max_room_size && w >= 2 * min + 1;
    const bool horizontal_ok = h > params_.max_room_size && h >= 2 * min + 1;
    if (!vertical_ok && !horizontal_ok) return;
    const bool vertical = vertical_ok && (!horizontal_ok || w >= h);
    const int lo = (vertical ? r.x0 : r.y0) + min;
    const int hi = (vertical ? r.x1 : r.y1) - min;
    std::vector<int> options;
    for (int at = lo; at <= hi; ++at) {
      const Cell a = vertical ? Cell{at, r.y0 - 1} : Cell{r.x0 - 1, at};
      const Cell b = vertical ? Cell{at, r.y1 + 1} : Cell{r.x1 + 1, at};
      if (endsOnWall(grid_, a) && endsOnWall(grid_, b)) options.push_back(at);
    }
    if (options.empty()) return;
    const int at = options[rng_.index(options.size())];
    const int length = vertical ? h : w;
    const int door = std::min(params_.door_width, length);
    const auto door_start = static_cast<int>(rng_.uniformInt(0, length - door));
    for (int i = 0; i < length; ++i) {
      if (i >= door_start && i < door_start + door) continue;
      const Cell c = vertical ? Cell{at, r.y0 + i} : Cell{r.x0 + i, at};
      grid_(c) = CellState::Occupied;
    }
    if (vertical) {
      stack.push_back({r.x0, r.y0, at - 1, r.y1});
      stack.push_back({at + 1, r.y0, r.x1, r.y1});
    } else {
      stack.push_back({r.x0, r.y0, r.x1, at - 1});
      stack.push_back({r.x0, at + 1, r.x1, r.y1});
    }
  }

  const RoomsParams& params_;
  Rng rng_;
  OccupancyGrid grid_;
};

}  // namespace

OccupancyGrid generateRooms(const RoomsParams& params, std::uint64_t seed) {
  params.validate();
  return RoomsBuilder(params, seed).build();
}

}  // namespace scout
