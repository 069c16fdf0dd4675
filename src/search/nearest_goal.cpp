#include "scout/search/nearest_goal.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "scout/core/error.hpp"
#include "scout/grid/motion.hpp"
#include "walk_back.hpp"

namespace scout::search {

NearestGoalSearch::NearestGoalSearch(SearchOptions options) : options_(options) {
  if (options_.connectivity != Connectivity::Four && options_.connectivity != Connectivity::Eight) {
    throw ParameterError("connectivity", std::to_string(static_cast<int>(options_.connectivity)),
                         "4 or 8");
  }
}

void NearestGoalSearch::beginRun(std::size_t cells) {
  if (stamp_.size() != cells) {
    stamp_.assign(cells, 0);
    is_goal_.assign(cells, 0);
    settled_stamp_ = 1;
  }
  if (cells_ != cells) {
    cells_ = cells;
    // new T[n] without () leaves the values uninitialised (see the header).
    if (options_.connectivity == Connectivity::Four) {
      dist_four_.reset(new std::uint32_t[cells]);
      queue_.reset(new std::uint32_t[cells]);
      queue_x_.reset(new std::uint32_t[cells]);
    } else {
      dist_eight_.reset(new double[cells]);
    }
  }
  if (settled_stamp_ >= std::numeric_limits<std::uint32_t>::max() - 2) {
    std::fill(stamp_.begin(), stamp_.end(), 0);
    settled_stamp_ = 1;
  }
  settled_stamp_ += 2;
}

std::size_t NearestGoalSearch::run(const PassabilityGrid& passable, Cell start,
                                   std::span<const Cell> goals) {
  if (passable.size() >= std::numeric_limits<std::uint32_t>::max()) {
    throw ParameterError("grid cells", std::to_string(passable.size()), "fewer than 2^32 - 1");
  }
  passable_ = &passable;
  start_ = start;
  nearest_.clear();
  expansions_ = 0;
  // A new generation even when nothing is searched: distance() must not report
  // cells of an earlier run.
  beginRun(passable.size());
  const auto passable_at = [&passable](Cell c) { return passable.contains(c) && passable(c) != 0; };
  if (!passable_at(start)) return 0;
  const auto start_index = static_cast<std::uint32_t>(passable.index(start));
  if (std::find(goals.begin(), goals.end(), start) != goals.end()) {
    // Nothing is nearer: the start alone, settled at 0.
    stamp_[start_index] = settled_stamp_;
    if (options_.connectivity == Connectivity::Four) {
      dist_four_[start_index] = 0;
    } else {
      dist_eight_[start_index] = 0.0;
    }
    nearest_.push_back(start);
    return 0;
  }
  bool any = false;
  for (const Cell goal : goals) {
    if (!passable_at(goal)) continue;
    is_goal_[passable.index(goal)] = 1;
    any = true;
  }
  if (any) {
    if (options_.connectivity == Connectivity::Four) {
      runFour(start_index);
    } else {
      runEight(start_index);
    }
  }
  for (const Cell goal : goals) {
    if (passable.contains(goal)) is_goal_[passable.index(goal)] = 0;
  }
  return expansions_;
}

void NearestGoalSearch::runFour(std::uint32_t start_index) {
  const PassabilityGrid& passable = *passable_;
  const auto width = static_cast<std::uint32_t>(passable.width());
  const std::uint8_t* p = passable.data();
  const std::uint8_t* is_goal = is_goal_.data();
  std::uint32_t* stamp = stamp_.data();
  std::uint32_t* dist = dist_four_.get();
  std::uint32_t* queue = queue_.get();
  std::uint32_t* queue_x = queue_x_.get();
  const auto cells = static_cast<std::uint32_t>(passable.size());
  const std::uint32_t settled_value = settled_stamp_;

  // Breadth-first: a distance is final when first assigned. Once a goal is
  // discovered at distance d, the rest of layer d - 1 is expanded, which
  // discovers every cell (and goal) at d; the walk back needs only layers < d.
  std::uint32_t nearest_layer = std::numeric_limits<std::uint32_t>::max();
  std::size_t head = 0;
  std::size_t tail = 0;
  dist[start_index] = 0;
  stamp[start_index] = settled_value;
  queue_x[tail] = start_index % width;
  queue[tail++] = start_index;
  std::size_t expanded = 0;
  const auto visit = [&](std::uint32_t n, std::uint32_t nx, std::uint32_t dn) {
    if (stamp[n] == settled_value) return;
    stamp[n] = settled_value;
    dist[n] = dn;
    queue_x[tail] = nx;
    queue[tail++] = n;
    if (is_goal[n] != 0) {
      nearest_layer = dn;
      nearest_.push_back({static_cast<int>(nx), static_cast<int>(n / width)});
    }
  };
  while (head < tail) {
    const std::uint32_t x = queue_x[head];
    const std::uint32_t i = queue[head++];
    const std::uint32_t dn = dist[i] + 1;
    if (dn > nearest_layer) break;
    ++expanded;
    if (i >= width && p[i - width]) visit(i - width, x, dn);
    if (x > 0 && p[i - 1]) visit(i - 1, x - 1, dn);
    if (x + 1 < width && p[i + 1]) visit(i + 1, x + 1, dn);
    if (i + width < cells && p[i + width]) visit(i + width, x, dn);
  }
  expansions_ = expanded;
}

void NearestGoalSearch::runEight(std::uint32_t start_index) {
  const PassabilityGrid& passable = *passable_;
  const auto width = static_cast<std::uint32_t>(passable.width());
  const auto height = static_cast<std::uint32_t>(passable.height());
  const std::uint8_t* p = passable.data();
  const std::uint8_t* is_goal = is_goal_.data();
  std::uint32_t* stamp = stamp_.data();
  double* dist = dist_eight_.get();
  const std::uint32_t settled_value = settled_stamp_;
  const std::uint32_t open = settled_stamp_ - 1;

  // MultiGoalSearch's Dijkstra, step for step, so the settled distances are
  // the same doubles; it only stops sooner.
  cardinal_queue_.clear();
  diagonal_queue_.clear();
  std::size_t cardinal_head = 0;
  std::size_t diagonal_head = 0;
  dist[start_index] = 0.0;
  stamp[start_index] = open;
  cardinal_queue_.push_back({0.0, start_index});
  std::size_t expanded = 0;
  bool found = false;
  double nearest_distance = 0.0;

  double di = 0.0;
  const auto relax = [&](std::uint32_t n, double cost, std::vector<QueueEntry>& queue) {
    const std::uint32_t s = stamp[n];
    if (s == settled_value) return;
    const double dn = di + cost;
    if (s == open && !(dn + detail::kLengthEpsilon < dist[n])) return;
    dist[n] = dn;
    stamp[n] = open;
    queue.push_back({dn, n});
  };

  for (;;) {
    const bool have_cardinal = cardinal_head < cardinal_queue_.size();
    const bool have_diagonal = diagonal_head < diagonal_queue_.size();
    if (!have_cardinal && !have_diagonal) break;
    std::uint32_t i = 0;
    if (have_cardinal &&
        (!have_diagonal || cardinal_queue_[cardinal_head].d <= diagonal_queue_[diagonal_head].d)) {
      i = cardinal_queue_[cardinal_head++].index;
    } else {
      i = diagonal_queue_[diagonal_head++].index;
    }
    if (stamp[i] == settled_value) continue;  // superseded by a shorter entry
    // Entries leave in nondecreasing distance order: past the nearest goals'
    // distance (equal within rounding), the layer is complete.
    if (found && dist[i] > nearest_distance + detail::kLengthEpsilon) break;
    stamp[i] = settled_value;
    ++expanded;
    const std::uint32_t y = i / width;
    const std::uint32_t x = i - y * width;
    if (is_goal[i] != 0) {
      if (!found) nearest_distance = dist[i];
      found = true;
      nearest_.push_back({static_cast<int>(x), static_cast<int>(y)});
    }
    // A step costs at least 1: once a goal is settled, nothing relaxed from
    // here could still be settled in this layer.
    if (found) continue;
    di = dist[i];
    const bool up = y > 0 && p[i - width];
    const bool left = x > 0 && p[i - 1];
    const bool right = x + 1 < width && p[i + 1];
    const bool down = y + 1 < height && p[i + width];
    if (up) relax(i - width, 1.0, cardinal_queue_);
    if (left) relax(i - 1, 1.0, cardinal_queue_);
    if (right) relax(i + 1, 1.0, cardinal_queue_);
    if (down) relax(i + width, 1.0, cardinal_queue_);
    if (up && left && p[i - width - 1]) relax(i - width - 1, kSqrt2, diagonal_queue_);
    if (up && right && p[i - width + 1]) relax(i - width + 1, kSqrt2, diagonal_queue_);
    if (down && left && p[i + width - 1]) relax(i + width - 1, kSqrt2, diagonal_queue_);
    if (down && right && p[i + width + 1]) relax(i + width + 1, kSqrt2, diagonal_queue_);
  }
  expansions_ = expanded;
}

double NearestGoalSearch::distance(Cell cell) const noexcept {
  if (passable_ == nullptr || !passable_->contains(cell)) return -1.0;
  const std::size_t index = passable_->index(cell);
  if (index >= stamp_.size() || !settled(index)) return -1.0;
  if (options_.connectivity == Connectivity::Four) return static_cast<double>(dist_four_[index]);
  return dist_eight_[index];
}

void NearestGoalSearch::appendPath(Cell goal, std::vector<Cell>& out) const {
  if (distance(goal) < 0.0) {
    throw Error("NearestGoalSearch::appendPath: goal (" + std::to_string(goal.x) + ", " +
                std::to_string(goal.y) + ") was not settled by the last run");
  }
  const std::uint32_t* stamp = stamp_.data();
  const std::uint32_t settled_value = settled_stamp_;
  // MultiGoalSearch's predecessor rule: only settled cells nearer than the goal
  // qualify, and those are all settled here too.
  if (options_.connectivity == Connectivity::Four) {
    const std::uint32_t* dist = dist_four_.get();
    detail::walkBack(*passable_, Connectivity::Four, start_, goal, out,
                     [stamp, dist, settled_value](std::size_t n, std::size_t current, int) {
                       return stamp[n] == settled_value && dist[n] + 1 == dist[current];
                     });
  } else {
    const double* dist = dist_eight_.get();
    detail::walkBack(*passable_, Connectivity::Eight, start_, goal, out,
                     [stamp, dist, settled_value](std::size_t n, std::size_t current, int k) {
                       return stamp[n] == settled_value &&
                              detail::octileStepBefore(dist[n], k, dist[current]);
                     });
  }
}

}  // namespace scout::search
