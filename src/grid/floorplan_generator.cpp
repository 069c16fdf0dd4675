#include "scout/grid/floorplan_generator.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

#include "scout/core/error.hpp"
#include "scout/core/random.hpp"
#include "scout/grid/components.hpp"

namespace scout {

void FloorplanParams::validate() const {
  requireInRange("width", width, 8, 16384);
  requireInRange("height", height, 8, 16384);
  requireInRange("corridor_width", corridor_width, 1, 64);
  requireInRange("min_room_size", min_room_size, 2, 1024);
  requireInRange("max_room_size", max_room_size, 2 * min_room_size + 1, 4096);
  requireInRange("door_width", door_width, 1, min_room_size);
  requireInRange("notches", notches, 0, 16);
  requireInRange("notch_size", notch_size, 0.1, 0.5);
  requireInRange("furniture", furniture, 0.0, 0.3);
}

namespace {

using Rect = FloorplanRect;

std::int64_t area(const Rect& r) {
  return static_cast<std::int64_t>(r.x1 - r.x0 + 1) * static_cast<std::int64_t>(r.y1 - r.y0 + 1);
}

bool inside(const Rect& r, Cell c) {
  return c.x >= r.x0 && c.x <= r.x1 && c.y >= r.y0 && c.y <= r.y1;
}

// A part of the building not split yet: its interior, and per side whether a
// corridor lies beyond the one-cell wall there (else the map's border does).
struct Zone {
  Rect r;
  bool top, bottom, left, right;
};

struct Region {
  Rect r;
  bool corridor;
  bool vertical;  // corridors: runs along y
  bool alive = true;
};

// The wall cells a door between regions a and b may use: row `line` from lo to
// hi when `row`, else column `line`.
struct Edge {
  int a, b;
  bool row;
  int line, lo, hi;
  [[nodiscard]] int length() const { return hi - lo + 1; }
};

class DisjointSets {
 public:
  explicit DisjointSets(std::size_t n) : parent_(n) {
    std::iota(parent_.begin(), parent_.end(), 0);
  }
  std::size_t find(std::size_t i) {
    while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
    return i;
  }
  bool unite(std::size_t a, std::size_t b) {
    a = find(a);
    b = find(b);
    if (a == b) return false;
    parent_[std::max(a, b)] = std::min(a, b);
    return true;
  }

 private:
  std::vector<std::size_t> parent_;
};

class FloorplanBuilder {
 public:
  FloorplanBuilder(const FloorplanParams& params, std::uint64_t seed)
      : p_(params),
        rng_(seed),
        grid_(params.width, params.height, CellState::Occupied),
        id_(params.width, params.height, -1) {}

  FloorplanLayout build() {
    layoutCorridors();
    std::vector<Rect> blocks;
    blocks.swap(blocks_);
    for (const Rect& block : blocks) splitRooms(block);
    for (std::size_t i = 0; i < regions_.size(); ++i) {
      label(regions_[i].r, static_cast<std::int32_t>(i));
    }
    for (const Region& r : regions_) free_ += area(r.r);
    cutNotches();
    trimCorridors();
    keepConnectedRegions();
    openDoors();
    placeFurniture();
    id_ = {};
    ensureConnected();
    FloorplanLayout out;
    for (const Region& r : regions_) {
      if (!r.alive) continue;
      (r.corridor ? out.corridors : out.rooms).push_back(r.r);
    }
    out.doors = std::move(doors_);
    out.grid = std::move(grid_);
    return out;
  }

 private:
  // Splits the building recursively by corridors while a part is longer than
  // two of the largest rooms and a corridor: first a spine along the longer
  // side, then across the longer side of each part, preferring a corridor that
  // meets the corridors around the part. A corridor and its two walls span the
  // part; at an end where the part meets another corridor's wall, it opens
  // through that wall into that corridor.
  void layoutCorridors() {
    const int cw = p_.corridor_width;
    const int min = p_.min_room_size;
    const int limit = 2 * p_.max_room_size + cw + 2;
    std::vector<Zone> stack{{{1, 1, p_.width - 2, p_.height - 2}, false, false, false, false}};
    while (!stack.empty()) {
      const Zone z = stack.back();
      stack.pop_back();
      const int w = z.r.x1 - z.r.x0 + 1;
      const int h = z.r.y1 - z.r.y0 + 1;
      const bool vertical_fits = w - cw - 2 >= 2 * min;
      const bool horizontal_fits = h - cw - 2 >= 2 * min;
      bool vertical_ok = w > limit && vertical_fits;
      bool horizontal_ok = h > limit && horizontal_fits;
      const bool root = !(z.top || z.bottom || z.left || z.right);
      if (root && (vertical_ok || horizontal_ok) && (w < h ? vertical_fits : horizontal_fits)) {
        // The first corridor is a spine along the building's longer side.
        vertical_ok = w < h;
        horizontal_ok = !vertical_ok;
      }
      if (!vertical_ok && !horizontal_ok) {
        blocks_.push_back(z.r);
        continue;
      }
      // Prefer the corridor that joins the corridors around the part.
      const bool vertical_joins = z.top || z.bottom;
      const bool horizontal_joins = z.left || z.right;
      bool vertical = vertical_ok;
      if (vertical_ok && horizontal_ok) {
        vertical = vertical_joins != horizontal_joins ? vertical_joins : w >= h;
      }
      const int rest = (vertical ? w : h) - cw - 2;
      const int lo = std::max(min, rest * 35 / 100);
      const auto first = static_cast<int>(rng_.uniformInt(lo, rest - lo));
      Region c{};
      c.corridor = true;
      c.vertical = vertical;
      if (vertical) {
        const int wall = z.r.x0 + first;
        c.r = {wall + 1, z.r.y0 - (z.top ? 1 : 0), wall + cw, z.r.y1 + (z.bottom ? 1 : 0)};
        stack.push_back({{z.r.x0, z.r.y0, wall - 1, z.r.y1}, z.top, z.bottom, z.left, true});
        stack.push_back({{wall + cw + 2, z.r.y0, z.r.x1, z.r.y1}, z.top, z.bottom, true, z.right});
      } else {
        const int wall = z.r.y0 + first;
        c.r = {z.r.x0 - (z.left ? 1 : 0), wall + 1, z.r.x1 + (z.right ? 1 : 0), wall + cw};
        stack.push_back({{z.r.x0, z.r.y0, z.r.x1, wall - 1}, z.top, true, z.left, z.right});
        stack.push_back({{z.r.x0, wall + cw + 2, z.r.x1, z.r.y1}, true, z.bottom, z.left, z.right});
      }
      fill(c.r, CellState::Free);
      regions_.push_back(c);
    }
  }

  // Binary space partition of a block into rooms by one-cell walls, as the
  // rooms generator does; the doors come later, once the outline is cut.
  void splitRooms(const Rect& block) {
    fill(block, CellState::Free);
    const int min = p_.min_room_size;
    std::vector<Rect> stack{block};
    while (!stack.empty()) {
      const Rect r = stack.back();
      stack.pop_back();
      const int w = r.x1 - r.x0 + 1;
      const int h = r.y1 - r.y0 + 1;
      const bool vertical_ok = w > p_.max_room_size && w >= 2 * min + 1;
      const bool horizontal_ok = h > p_.max_room_size && h >= 2 * min + 1;
      if (!vertical_ok && !horizontal_ok) {
        Region room{};
        room.r = r;
        regions_.push_back(room);
        continue;
      }
      const bool vertical = vertical_ok && (!horizontal_ok || w >= h);
      if (vertical) {
        const auto at = static_cast<int>(rng_.uniformInt(r.x0 + min, r.x1 - min));
        fill({at, r.y0, at, r.y1}, CellState::Occupied);
        stack.push_back({r.x0, r.y0, at - 1, r.y1});
        stack.push_back({at + 1, r.y0, r.x1, r.y1});
      } else {
        const auto at = static_cast<int>(rng_.uniformInt(r.y0 + min, r.y1 - min));
        fill({r.x0, at, r.x1, at}, CellState::Occupied);
        stack.push_back({r.x0, r.y0, r.x1, at - 1});
        stack.push_back({r.x0, at + 1, r.x1, r.y1});
      }
    }
  }

  // Each notch removes rooms whose centre lies in a rectangle at a corner or a
  // side of the map, nearest the anchor first, and only rooms that touch the
  // outside already, so a notch grows inwards from the outline. A room stays
  // when its removal would leave less than 30 % of the map free, or when its
  // neighbours are not joined around it.
  void cutNotches() {
    if (p_.notches == 0) return;
    const auto floor = static_cast<std::int64_t>(
        std::ceil(0.3 * static_cast<double>(p_.width) * static_cast<double>(p_.height)));
    neighbours_.assign(regions_.size(), {});
    for (const Edge& e : edges()) {
      neighbours_[static_cast<std::size_t>(e.a)].push_back(static_cast<std::size_t>(e.b));
      neighbours_[static_cast<std::size_t>(e.b)].push_back(static_cast<std::size_t>(e.a));
    }
    joins_.assign(regions_.size(), {});
    for (const auto& [a, b] : corridorJoins()) joins_[a].push_back(b);
    stamp_.assign(regions_.size(), 0);
    std::vector<bool> outside(regions_.size());
    std::size_t rooms = 0;
    for (std::size_t i = 0; i < regions_.size(); ++i) {
      const Rect& r = regions_[i].r;
      outside[i] = r.x0 == 1 || r.y0 == 1 || r.x1 == p_.width - 2 || r.y1 == p_.height - 2;
      if (!regions_[i].corridor) ++rooms;
    }
    for (int n = 0; n < p_.notches; ++n) {
      const Rect notch = drawNotch();
      const Cell anchor = anchor_;
      std::vector<std::size_t> candidates;
      for (std::size_t i = 0; i < regions_.size(); ++i) {
        const Region& room = regions_[i];
        if (room.corridor || !room.alive) continue;
        const Cell centre{(room.r.x0 + room.r.x1) / 2, (room.r.y0 + room.r.y1) / 2};
        if (inside(notch, centre) || inside(room.r, anchor)) candidates.push_back(i);
      }
      const auto distance = [&](std::size_t i) {
        const Rect& r = regions_[i].r;
        const std::int64_t dx = (r.x0 + r.x1) / 2 - anchor.x;
        const std::int64_t dy = (r.y0 + r.y1) / 2 - anchor.y;
        return dx * dx + dy * dy;
      };
      std::sort(candidates.begin(), candidates.end(), [&](std::size_t a, std::size_t b) {
        const std::int64_t da = distance(a);
        const std::int64_t db = distance(b);
        return da != db ? da < db : a < b;
      });
      for (bool removed = true; removed;) {
        removed = false;
        for (std::size_t k : candidates) {
          if (!regions_[k].alive || !outside[k] || rooms <= 2) continue;
          if (free_ - area(regions_[k].r) < floor || !joinedAround(k)) continue;
          if (!removeRoom(k, floor)) continue;
          --rooms;
          for (std::size_t j : neighbours_[k]) outside[j] = true;
          removed = true;
        }
      }
    }
  }

  // Removes room k and trims the corridors that served only it; undoes both
  // and returns false if that would leave fewer than `floor` cells free.
  bool removeRoom(std::size_t k, std::int64_t floor) {
    const std::int64_t before = free_;
    std::vector<std::pair<std::size_t, Region>> log{{k, regions_[k]}};
    kill(k);
    std::vector<std::size_t> work;
    for (std::size_t j : neighbours_[k]) {
      if (regions_[j].corridor) work.push_back(j);
    }
    while (!work.empty()) {
      const std::size_t c = work.back();
      work.pop_back();
      if (!regions_[c].alive) continue;
      const Region saved = regions_[c];
      if (!trim(c)) continue;
      log.emplace_back(c, saved);
      if (!regions_[c].alive) work.insert(work.end(), joins_[c].begin(), joins_[c].end());
    }
    if (free_ >= floor) return true;
    for (auto it = log.rbegin(); it != log.rend(); ++it) {
      regions_[it->first] = it->second;
      fill(it->second.r, CellState::Free);
      label(it->second.r, static_cast<std::int32_t>(it->first));
    }
    free_ = before;
    return false;
  }

  // Whether the live neighbours of room k stay joined without it, through
  // themselves and the rooms next to them (a local test, so it is cheap on
  // large maps; it may refuse a room whose removal would have been harmless).
  bool joinedAround(std::size_t k) {
    ++stamp_id_;
    std::vector<std::size_t> local;  // the neighbourhood, k excluded
    const auto add = [&](std::size_t i) {
      if (i == k || !regions_[i].alive || stamp_[i] == stamp_id_) return;
      stamp_[i] = stamp_id_;
      local.push_back(i);
    };
    for (std::size_t i : neighbours_[k]) add(i);
    const std::size_t first_ring = local.size();
    if (first_ring <= 1) return true;
    for (std::size_t n = 0; n < first_ring; ++n) {
      if (regions_[local[n]].corridor) continue;
      for (std::size_t i : neighbours_[local[n]]) add(i);
    }
    DisjointSets sets(local.size());
    const auto position = [&](std::size_t i) {
      return static_cast<std::size_t>(std::find(local.begin(), local.end(), i) - local.begin());
    };
    for (std::size_t n = 0; n < local.size(); ++n) {
      const std::size_t u = local[n];
      const std::vector<std::size_t>& next = regions_[u].corridor ? joins_[u] : neighbours_[u];
      for (std::size_t v : next) {
        if (v != k && regions_[v].alive && stamp_[v] == stamp_id_) sets.unite(n, position(v));
      }
    }
    for (std::size_t n = 1; n < first_ring; ++n) {
      if (sets.find(n) != sets.find(0)) return false;
    }
    return true;
  }

  // A notch rectangle; sets anchor_ to the cell of the outline it grows from.
  Rect drawNotch() {
    const int max_w = std::max(1, static_cast<int>(p_.notch_size * p_.width));
    const int max_h = std::max(1, static_cast<int>(p_.notch_size * p_.height));
    const auto nw = static_cast<int>(rng_.uniformInt(std::max(1, max_w / 3), max_w));
    const auto nh = static_cast<int>(rng_.uniformInt(std::max(1, max_h / 3), max_h));
    const int right = p_.width - 2;
    const int bottom = p_.height - 2;
    const bool corner = rng_.uniformInt(0, 2) < 2;
    const auto side = static_cast<int>(rng_.uniformInt(0, 3));
    if (corner) {
      const bool east = (side & 1) != 0;
      const bool south = (side & 2) != 0;
      anchor_ = {east ? right : 1, south ? bottom : 1};
      const int x0 = east ? right - nw + 1 : 1;
      const int y0 = south ? bottom - nh + 1 : 1;
      return {x0, y0, x0 + nw - 1, y0 + nh - 1};
    }
    if (side < 2) {  // top or bottom side
      const auto x = static_cast<int>(rng_.uniformInt(1, right));
      anchor_ = {x, side == 0 ? 1 : bottom};
      const int y0 = side == 0 ? 1 : bottom - nh + 1;
      return {x - nw / 2, y0, x - nw / 2 + nw - 1, y0 + nh - 1};
    }
    const auto y = static_cast<int>(rng_.uniformInt(1, bottom));
    anchor_ = {side == 2 ? 1 : right, y};
    const int x0 = side == 2 ? 1 : right - nw + 1;
    return {x0, y - nh / 2, x0 + nw - 1, y - nh / 2 + nh - 1};
  }

  // Shortens corridors from their ends while an end serves nothing (no room
  // beside it, no corridor joining it), until no corridor changes.
  void trimCorridors() {
    for (bool changed = true; changed;) {
      changed = false;
      for (std::size_t k = 0; k < regions_.size(); ++k) {
        if (regions_[k].corridor && regions_[k].alive && trim(k)) changed = true;
      }
    }
  }

  // Trims both ends of corridor k, and removes it whole if then it serves no
  // room and joins at most one corridor (a dead branch); whether anything was cut.
  bool trim(std::size_t k) {
    bool cut = false;
    for (bool first : {true, false}) {
      while (regions_[k].alive && !serves(k, first)) {
        trimEnd(k, first);
        cut = true;
      }
    }
    if (regions_[k].alive && deadBranch(k)) {
      kill(k);
      cut = true;
    }
    return cut;
  }

  // A corridor's cells as cross-sections t = a0 .. a1 along it, each from c0
  // to c1 across.
  struct Axis {
    bool vertical;
    int a0, a1, c0, c1;
    [[nodiscard]] Cell at(int along, int across) const {
      return vertical ? Cell{across, along} : Cell{along, across};
    }
  };
  [[nodiscard]] Axis axis(std::size_t k) const {
    const Region& c = regions_[k];
    if (c.vertical) return {true, c.r.y0, c.r.y1, c.r.x0, c.r.x1};
    return {false, c.r.x0, c.r.x1, c.r.y0, c.r.y1};
  }

  // Whether a live room lies beside cross-section t of corridor k, beyond its wall.
  [[nodiscard]] bool roomBeside(std::size_t k, int t) const {
    const Axis a = axis(k);
    for (const Cell c : {a.at(t, a.c0 - 2), a.at(t, a.c1 + 2)}) {
      if (grid_.contains(c) && id_(c) >= 0 &&
          !regions_[static_cast<std::size_t>(id_(c))].corridor) {
        return true;
      }
    }
    return false;
  }

  // Appends the other corridors that cross-section t of corridor k joins.
  void joinsAt(std::size_t k, int t, std::vector<std::size_t>& out) const {
    const Axis a = axis(k);
    const auto take = [&](Cell c) {
      if (grid_.contains(c) && id_(c) >= 0 && static_cast<std::size_t>(id_(c)) != k) {
        out.push_back(static_cast<std::size_t>(id_(c)));
      }
    };
    take(a.at(t, a.c0 - 1));
    take(a.at(t, a.c1 + 1));
    for (int u = a.c0; u <= a.c1; ++u) {
      if (t == a.a0) take(a.at(t - 1, u));
      if (t == a.a1) take(a.at(t + 1, u));
    }
  }

  // Whether the first (or last) cross-section of corridor k is beside a room
  // or joins another corridor.
  [[nodiscard]] bool serves(std::size_t k, bool first) const {
    const Axis a = axis(k);
    const int t = first ? a.a0 : a.a1;
    if (roomBeside(k, t)) return true;
    std::vector<std::size_t> joins;
    joinsAt(k, t, joins);
    return !joins.empty();
  }

  [[nodiscard]] bool deadBranch(std::size_t k) const {
    const Axis a = axis(k);
    std::vector<std::size_t> joins;
    for (int t = a.a0; t <= a.a1; ++t) {
      if (roomBeside(k, t)) return false;
      joinsAt(k, t, joins);
    }
    std::sort(joins.begin(), joins.end());
    return std::unique(joins.begin(), joins.end()) - joins.begin() <= 1;
  }

  void trimEnd(std::size_t k, bool first) {
    Region& c = regions_[k];
    Rect& r = c.r;
    Rect cut = r;
    if (c.vertical) {
      cut.y0 = cut.y1 = first ? r.y0 : r.y1;
      (first ? r.y0 : r.y1) += first ? 1 : -1;
    } else {
      cut.x0 = cut.x1 = first ? r.x0 : r.x1;
      (first ? r.x0 : r.x1) += first ? 1 : -1;
    }
    free_ -= area(cut);
    fill(cut, CellState::Occupied);
    label(cut, -1);
    if (r.x0 > r.x1 || r.y0 > r.y1) c.alive = false;
  }

  // Removes the regions a notch has cut off from the largest part of the
  // building (by cells), so that doors can join all that is left.
  void keepConnectedRegions() {
    DisjointSets sets(regions_.size());
    for (const auto& [a, b] : corridorJoins()) sets.unite(a, b);
    for (const Edge& e : edges()) {
      sets.unite(static_cast<std::size_t>(e.a), static_cast<std::size_t>(e.b));
    }
    std::vector<std::int64_t> cells(regions_.size(), 0);
    for (std::size_t i = 0; i < regions_.size(); ++i) {
      if (regions_[i].alive) cells[sets.find(i)] += area(regions_[i].r);
    }
    const auto best =
        static_cast<std::size_t>(std::max_element(cells.begin(), cells.end()) - cells.begin());
    for (std::size_t i = 0; i < regions_.size(); ++i) {
      if (regions_[i].alive && sets.find(i) != best) kill(i);
    }
  }

  // One door for every room beside a corridor, to one such corridor; then
  // doors along a random spanning forest of what is still apart, full-width
  // doors first. Closing the doors again leaves every room on its own.
  void openDoors() {
    DisjointSets sets(regions_.size());
    for (const auto& [a, b] : corridorJoins()) sets.unite(a, b);
    std::vector<Edge> all = edges();
    std::vector<std::vector<std::size_t>> to_corridor(regions_.size());
    for (std::size_t i = 0; i < all.size(); ++i) {
      if (regions_[static_cast<std::size_t>(all[i].b)].corridor) {
        to_corridor[static_cast<std::size_t>(all[i].a)].push_back(i);
      }
    }
    std::vector<std::size_t> rooms;
    for (std::size_t i = 0; i < regions_.size(); ++i) {
      if (regions_[i].alive && !regions_[i].corridor) rooms.push_back(i);
    }
    shuffle(rooms);
    std::vector<bool> used(all.size(), false);
    for (std::size_t room : rooms) {
      std::vector<std::size_t> options;
      for (std::size_t e : to_corridor[room]) {
        if (all[e].length() >= p_.door_width) options.push_back(e);
      }
      if (options.empty()) options = to_corridor[room];
      if (options.empty()) continue;
      const std::size_t e = options[rng_.index(options.size())];
      openDoor(all[e]);
      used[e] = true;
      sets.unite(static_cast<std::size_t>(all[e].a), static_cast<std::size_t>(all[e].b));
    }
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < all.size(); ++i) {
      if (!used[i]) order.push_back(i);
    }
    shuffle(order);
    std::stable_partition(order.begin(), order.end(),
                          [&](std::size_t e) { return all[e].length() >= p_.door_width; });
    for (std::size_t e : order) {
      if (sets.unite(static_cast<std::size_t>(all[e].a), static_cast<std::size_t>(all[e].b))) {
        openDoor(all[e]);
      }
    }
  }

  void openDoor(const Edge& e) {
    const int width = std::min(p_.door_width, e.length());
    const auto start = static_cast<int>(rng_.uniformInt(e.lo, e.hi - width + 1));
    for (int i = start; i < start + width; ++i) {
      const Cell c = e.row ? Cell{i, e.line} : Cell{e.line, i};
      grid_(c) = CellState::Free;
      doors_.push_back(c);
    }
    free_ += width;
  }

  // Blocks of 1 .. 3 cells a side at random places in each room until the
  // room's share is reached (or enough tries failed). A block goes only where
  // the free cells of the room around it stay one connected run and no door
  // opens onto it, so that no room is cut in two and no door is blocked.
  void placeFurniture() {
    if (p_.furniture <= 0) return;
    const auto floor = static_cast<std::int64_t>(
        std::ceil(0.25 * static_cast<double>(p_.width) * static_cast<double>(p_.height)));
    for (const Region& room : regions_) {
      if (room.corridor || !room.alive) continue;
      const Rect& r = room.r;
      const int w = r.x1 - r.x0 + 1;
      const int h = r.y1 - r.y0 + 1;
      const auto target =
          static_cast<std::int64_t>(p_.furniture * static_cast<double>(area(r)) + rng_.uniform01());
      const int side = std::clamp(std::min(w, h) / 3, 1, 3);
      std::int64_t covered = 0;
      for (std::int64_t tries = 0; covered < target && tries < 10 + 4 * target; ++tries) {
        auto bw = static_cast<int>(rng_.uniformInt(1, side));
        auto bh = static_cast<int>(rng_.uniformInt(1, side));
        if (covered + bw * bh > target) {
          bw = static_cast<int>(std::min<std::int64_t>(bw, target - covered));
          bh = 1;
        }
        const auto x = static_cast<int>(rng_.uniformInt(r.x0, r.x1 - bw + 1));
        const auto y = static_cast<int>(rng_.uniformInt(r.y0, r.y1 - bh + 1));
        const Rect block{x, y, x + bw - 1, y + bh - 1};
        if (free_ - area(block) < floor) return;
        if (!canFurnish(r, block)) continue;
        fill(block, CellState::Occupied);
        covered += area(block);
        free_ -= area(block);
      }
    }
  }

  bool canFurnish(const Rect& room, const Rect& block) const {
    for (int y = block.y0; y <= block.y1; ++y) {
      for (int x = block.x0; x <= block.x1; ++x) {
        if (grid_(Cell{x, y}) != CellState::Free) return false;
      }
    }
    // The ring around the block as a cycle of 4-adjacent cells.
    std::vector<Cell> ring;
    for (int x = block.x0 - 1; x <= block.x1 + 1; ++x) ring.push_back({x, block.y0 - 1});
    for (int y = block.y0; y <= block.y1 + 1; ++y) ring.push_back({block.x1 + 1, y});
    for (int x = block.x1; x >= block.x0 - 1; --x) ring.push_back({x, block.y1 + 1});
    for (int y = block.y1; y >= block.y0; --y) ring.push_back({block.x0 - 1, y});
    std::vector<bool> open(ring.size());
    bool any = false;
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const bool is_free = grid_(ring[i]) == CellState::Free;
      if (is_free && !inside(room, ring[i])) return false;  // a door
      open[i] = is_free;
      any = any || is_free;
    }
    int runs = 0;
    for (std::size_t i = 0; i < ring.size(); ++i) {
      if (open[i] && !open[(i + 1) % ring.size()]) ++runs;
    }
    return any && runs <= 1;
  }

  // The layout joins every free cell by construction; this is the check, and
  // the repair should it ever fail: open one-cell walls between components,
  // then drop whatever is still apart from the largest.
  void ensureConnected() {
    Components parts = freeComponents(grid_);
    if (parts.count() <= 1) return;
    DisjointSets sets(parts.count());
    const auto join = [&](Cell wall, Cell a, Cell b) {
      const std::int32_t la = parts.label(a);
      const std::int32_t lb = parts.label(b);
      if (la < 0 || lb < 0) return;
      if (!sets.unite(static_cast<std::size_t>(la), static_cast<std::size_t>(lb))) return;
      grid_(wall) = CellState::Free;
      doors_.push_back(wall);
    };
    for (int y = 1; y < p_.height - 1; ++y) {
      for (int x = 1; x < p_.width - 1; ++x) {
        if (grid_(Cell{x, y}) != CellState::Occupied) continue;
        join({x, y}, {x - 1, y}, {x + 1, y});
        if (grid_(Cell{x, y}) != CellState::Occupied) continue;
        join({x, y}, {x, y - 1}, {x, y + 1});
      }
    }
    parts = freeComponents(grid_);
    if (parts.count() <= 1) return;
    const std::int32_t keep = parts.largest();
    for (std::size_t i = 0; i < grid_.size(); ++i) {
      if (parts.label[i] >= 0 && parts.label[i] != keep) grid_[i] = CellState::Occupied;
    }
  }

  // Walls a door could open between two live regions, found from each room's
  // four sides: one edge per neighbour and side, a room-room edge once.
  [[nodiscard]] std::vector<Edge> edges() const {
    std::vector<Edge> out;
    for (std::size_t k = 0; k < regions_.size(); ++k) {
      const Region& room = regions_[k];
      if (room.corridor || !room.alive) continue;
      const Rect& r = room.r;
      scanSide(k, true, r.y0 - 1, -1, r.x0, r.x1, out);
      scanSide(k, true, r.y1 + 1, 1, r.x0, r.x1, out);
      scanSide(k, false, r.x0 - 1, -1, r.y0, r.y1, out);
      scanSide(k, false, r.x1 + 1, 1, r.y0, r.y1, out);
    }
    return out;
  }

  void scanSide(std::size_t k, bool row, int line, int step, int lo, int hi,
                std::vector<Edge>& out) const {
    Edge run{static_cast<int>(k), -1, row, line, 0, -1};
    const auto flush = [&] {
      if (run.b >= 0) {
        const Region& other = regions_[static_cast<std::size_t>(run.b)];
        if (other.corridor || run.b > run.a) out.push_back(run);
      }
      run.b = -1;
    };
    for (int i = lo; i <= hi; ++i) {
      const Cell wall = row ? Cell{i, line} : Cell{line, i};
      const Cell across = row ? Cell{i, line + step} : Cell{line + step, i};
      int b = -1;
      if (grid_.contains(across) && id_(wall) < 0 && grid_(wall) == CellState::Occupied) {
        b = id_(across);
      }
      if (b != run.b) {
        flush();
        if (b >= 0) {
          run.b = b;
          run.lo = i;
        }
      }
      run.hi = i;
    }
    flush();
  }

  // Pairs of live corridors that touch (a corridor opening into another).
  [[nodiscard]] std::vector<std::pair<std::size_t, std::size_t>> corridorJoins() const {
    std::vector<std::pair<std::size_t, std::size_t>> out;
    const auto touch = [&](std::size_t k, Cell c) {
      if (!grid_.contains(c) || id_(c) < 0) return;
      const auto j = static_cast<std::size_t>(id_(c));
      if (j != k && regions_[j].corridor) out.emplace_back(k, j);
    };
    for (std::size_t k = 0; k < regions_.size(); ++k) {
      const Region& c = regions_[k];
      if (!c.corridor || !c.alive) continue;
      for (int x = c.r.x0; x <= c.r.x1; ++x) {
        touch(k, {x, c.r.y0 - 1});
        touch(k, {x, c.r.y1 + 1});
      }
      for (int y = c.r.y0; y <= c.r.y1; ++y) {
        touch(k, {c.r.x0 - 1, y});
        touch(k, {c.r.x1 + 1, y});
      }
    }
    return out;
  }

  void kill(std::size_t k) {
    regions_[k].alive = false;
    free_ -= area(regions_[k].r);
    fill(regions_[k].r, CellState::Occupied);
    label(regions_[k].r, -1);
  }

  template <typename T>
  void shuffle(std::vector<T>& v) {
    for (std::size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[rng_.index(i)]);
  }

  void fill(const Rect& r, CellState s) {
    for (int y = r.y0; y <= r.y1; ++y) {
      for (int x = r.x0; x <= r.x1; ++x) grid_(Cell{x, y}) = s;
    }
  }
  void label(const Rect& r, std::int32_t id) {
    for (int y = r.y0; y <= r.y1; ++y) {
      for (int x = r.x0; x <= r.x1; ++x) id_(Cell{x, y}) = id;
    }
  }

  const FloorplanParams& p_;
  Rng rng_;
  OccupancyGrid grid_;
  Grid<std::int32_t> id_;  // region of each corridor or room cell, -1 elsewhere
  std::vector<Region> regions_;
  std::vector<Rect> blocks_;
  std::vector<Cell> doors_;
  // Notches: neighbours (through walls) and corridor joins of each region,
  // and a visit stamp per region.
  std::vector<std::vector<std::size_t>> neighbours_;
  std::vector<std::vector<std::size_t>> joins_;
  std::vector<std::uint32_t> stamp_;
  std::uint32_t stamp_id_ = 0;
  std::int64_t free_ = 0;  // free cells
  Cell anchor_;
};

}  // namespace

FloorplanLayout generateFloorplanLayout(const FloorplanParams& params, std::uint64_t seed) {
  params.validate();
  return FloorplanBuilder(params, seed).build();
}

OccupancyGrid generateFloorplan(const FloorplanParams& params, std::uint64_t seed) {
  return generateFloorplanLayout(params, seed).grid;
}

}  // namespace scout
