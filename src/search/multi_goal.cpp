#include "scout/search/multi_goal.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "scout/core/error.hpp"
#include "scout/grid/motion.hpp"
#include "walk_back.hpp"

namespace scout::search {
namespace {

bool passableCell(const PassabilityGrid& passable, Cell c) {
  return passable.contains(c) && passable(c) != 0;
}

}  // namespace

MultiGoalSearch::MultiGoalSearch(SearchOptions options) : options_(options), astar_(options) {
  if (options_.connectivity != Connectivity::Four && options_.connectivity != Connectivity::Eight) {
    throw ParameterError("connectivity", std::to_string(static_cast<int>(options_.connectivity)),
                         "4 or 8");
  }
}

void MultiGoalSearch::beginRun(std::size_t cells) {
  if (stamp_.size() != cells) {
    stamp_.assign(cells, 0);
    is_goal_.assign(cells, 0);
    settled_stamp_ = 1;
  }
  if (options_.connectivity == Connectivity::Four) {
    if (dist_four_.size() != cells) {
      dist_four_.resize(cells);
      queue_.resize(cells);
      queue_x_.resize(cells);
    }
  } else if (dist_eight_.size() != cells) {
    dist_eight_.resize(cells);
  }
  if (settled_stamp_ >= std::numeric_limits<std::uint32_t>::max() - 2) {
    std::fill(stamp_.begin(), stamp_.end(), 0);
    settled_stamp_ = 1;
  }
  settled_stamp_ += 2;
}

std::size_t MultiGoalSearch::run(const PassabilityGrid& passable, Cell start,
                                 std::span<const Cell> goals) {
  if (passable.size() >= std::numeric_limits<std::uint32_t>::max()) {
    throw ParameterError("grid cells", std::to_string(passable.size()), "fewer than 2^32 - 1");
  }
  passable_ = &passable;
  start_ = start;
  goals_.assign(goals.begin(), goals.end());
  goal_status_.assign(goals_.size(), SearchStatus::NoPath);
  expansions_ = 0;
  // A new generation even when nothing is searched: distance() must not report
  // cells of an earlier run.
  beginRun(passable.size());

  if (!passableCell(passable, start)) {
    std::fill(goal_status_.begin(), goal_status_.end(), SearchStatus::StartBlocked);
    return 0;
  }
  const auto start_index = static_cast<std::uint32_t>(passable.index(start));
  std::size_t remaining = 0;  // distinct goals still to settle
  distinct_goals_.clear();
  for (std::size_t i = 0; i < goals_.size(); ++i) {
    const Cell goal = goals_[i];
    if (!passableCell(passable, goal)) {
      goal_status_[i] = SearchStatus::GoalBlocked;
    } else if (goal == start) {
      goal_status_[i] = SearchStatus::Found;
    } else if (is_goal_[passable.index(goal)] == 0) {
      is_goal_[passable.index(goal)] = 1;
      distinct_goals_.push_back(static_cast<std::uint32_t>(i));
      ++remaining;
    }
  }
  far_.clear();
  if (remaining > 0) {
    if (options_.connectivity == Connectivity::Four) {
      if (runFour(start_index, remaining)) {
        // Stopped early: AStar for each goal left (once per distinct cell).
        for (const std::uint32_t g : distinct_goals_) {
          const std::size_t index = passable.index(goals_[g]);
          if (settled(index)) continue;
          far_.emplace_back(index, PathResult{});
          astar_.find(passable, start, goals_[g], far_.back().second);
          expansions_ += astar_.expansions();
        }
      }
    } else {
      runEight(start_index, remaining);
    }
  } else {
    stamp_[start_index] = settled_stamp_;
    if (options_.connectivity == Connectivity::Four) {
      dist_four_[start_index] = 0;
    } else {
      dist_eight_[start_index] = 0.0;
    }
  }
  for (std::size_t i = 0; i < goals_.size(); ++i) {
    if (goal_status_[i] != SearchStatus::NoPath) continue;
    const std::size_t index = passable.index(goals_[i]);
    is_goal_[index] = 0;
    if (settled(index)) goal_status_[i] = SearchStatus::Found;
    if (const PathResult* far = farResult(index)) goal_status_[i] = far->status;
  }
  return expansions_;
}

const PathResult* MultiGoalSearch::farResult(std::size_t cell_index) const noexcept {
  for (const auto& [index, result] : far_) {
    if (index == cell_index) return &result;
  }
  return nullptr;
}

bool MultiGoalSearch::runFour(std::uint32_t start_index, std::size_t remaining) {
  const PassabilityGrid& passable = *passable_;
  const auto width = static_cast<std::uint32_t>(passable.width());
  const auto height = static_cast<std::uint32_t>(passable.height());
  const std::uint8_t* p = passable.data();
  const std::uint8_t* is_goal = is_goal_.data();
  std::uint32_t* stamp = stamp_.data();
  std::uint32_t* dist = dist_four_.data();
  std::uint32_t* queue = queue_.data();
  std::uint32_t* queue_x = queue_x_.data();
  const std::uint32_t cells = width * height;
  const std::uint32_t settled_value = settled_stamp_;

  // Breadth-first: a distance is final when first assigned, so a cell counts as
  // settled on discovery and the run can stop at the last goal's discovery; every
  // cell nearer than that goal has been discovered by then.
  std::size_t head = 0;
  std::size_t tail = 0;
  dist[start_index] = 0;
  stamp[start_index] = settled_value;
  queue_x[tail] = start_index % width;
  queue[tail++] = start_index;
  std::size_t expanded = 0;
  const auto visit = [&](std::uint32_t n, std::uint32_t nx, std::uint32_t dn) {
    if (stamp[n] == settled_value) return false;
    stamp[n] = settled_value;
    dist[n] = dn;
    queue_x[tail] = nx;
    queue[tail++] = n;
    return is_goal[n] != 0 && --remaining == 0;
  };
  // Whether every goal left is more than twice `radius` away: then one A* each
  // costs less than flooding on to them (checked every 16 layers from 32 on).
  const auto sx = static_cast<std::int64_t>(start_.x);
  const auto sy = static_cast<std::int64_t>(start_.y);
  const auto onlyFarGoalsLeft = [&](std::uint32_t radius) {
    for (const std::uint32_t g : distinct_goals_) {
      const Cell goal = goals_[g];
      if (stamp[passable.index(goal)] == settled_value) continue;
      if (std::abs(goal.x - sx) + std::abs(goal.y - sy) <= 2 * static_cast<std::int64_t>(radius)) {
        return false;
      }
    }
    return true;
  };
  std::uint32_t layer = 0;
  while (head < tail) {
    const std::uint32_t x = queue_x[head];
    const std::uint32_t i = queue[head++];
    if (dist[i] != layer) {
      layer = dist[i];
      if (layer >= 32 && layer % 16 == 0 && onlyFarGoalsLeft(layer)) {
        expansions_ = expanded;
        return true;
      }
    }
    ++expanded;
    const std::uint32_t dn = dist[i] + 1;
    if (i >= width && p[i - width] && visit(i - width, x, dn)) break;
    if (x > 0 && p[i - 1] && visit(i - 1, x - 1, dn)) break;
    if (x + 1 < width && p[i + 1] && visit(i + 1, x + 1, dn)) break;
    if (i + width < cells && p[i + width] && visit(i + width, x, dn)) break;
  }
  expansions_ = expanded;
  return false;
}

void MultiGoalSearch::runEight(std::uint32_t start_index, std::size_t remaining) {
  const PassabilityGrid& passable = *passable_;
  const auto width = static_cast<std::uint32_t>(passable.width());
  const auto height = static_cast<std::uint32_t>(passable.height());
  const std::uint8_t* p = passable.data();
  const std::uint8_t* is_goal = is_goal_.data();
  std::uint32_t* stamp = stamp_.data();
  double* dist = dist_eight_.data();
  const std::uint32_t settled_value = settled_stamp_;
  const std::uint32_t open = settled_stamp_ - 1;

  cardinal_queue_.clear();
  diagonal_queue_.clear();
  std::size_t cardinal_head = 0;
  std::size_t diagonal_head = 0;
  dist[start_index] = 0.0;
  stamp[start_index] = open;
  cardinal_queue_.push_back({0.0, start_index});
  std::size_t expanded = 0;

  double di = 0.0;
  const auto relax = [&](std::uint32_t n, double cost, std::vector<QueueEntry>& queue) {
    const std::uint32_t s = stamp[n];
    if (s == settled_value) return;
    const double dn = di + cost;
    // Ties within rounding keep the first entry: no duplicate queue work.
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
    stamp[i] = settled_value;
    ++expanded;
    // Every cell nearer than the last goal was settled before it, which is all
    // the walk back needs.
    if (is_goal[i] != 0 && --remaining == 0) break;
    di = dist[i];
    const std::uint32_t y = i / width;
    const std::uint32_t x = i - y * width;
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

void MultiGoalSearch::checkGoalIndex(std::size_t i) const {
  if (i >= goals_.size()) {
    throw ParameterError("goal index", std::to_string(i),
                         "an index below the goal count " + std::to_string(goals_.size()));
  }
}

SearchStatus MultiGoalSearch::status(std::size_t i) const {
  checkGoalIndex(i);
  return goal_status_[i];
}

double MultiGoalSearch::length(std::size_t i) const {
  checkGoalIndex(i);
  if (goal_status_[i] != SearchStatus::Found) return -1.0;
  return distance(goals_[i]);
}

PathResult MultiGoalSearch::result(std::size_t i) const {
  checkGoalIndex(i);
  PathResult out;
  out.status = goal_status_[i];
  if (out.status == SearchStatus::Found) {
    out.length = distance(goals_[i]);
    appendPath(goals_[i], out.path);
  }
  return out;
}

double MultiGoalSearch::distance(Cell cell) const noexcept {
  if (passable_ == nullptr || !passable_->contains(cell)) return -1.0;
  const std::size_t index = passable_->index(cell);
  if (const PathResult* far = farResult(index)) {
    return far->status == SearchStatus::Found ? far->length : -1.0;
  }
  if (index >= stamp_.size() || !settled(index)) return -1.0;
  if (options_.connectivity == Connectivity::Four) return static_cast<double>(dist_four_[index]);
  return dist_eight_[index];
}

void MultiGoalSearch::appendPath(Cell goal, std::vector<Cell>& out) const {
  if (distance(goal) < 0.0) {
    throw Error("MultiGoalSearch::appendPath: goal (" + std::to_string(goal.x) + ", " +
                std::to_string(goal.y) + ") was not settled by the last run");
  }
  if (const PathResult* far = farResult(passable_->index(goal))) {
    out.insert(out.end(), far->path.begin(), far->path.end());
    return;
  }
  const std::uint32_t* stamp = stamp_.data();
  const std::uint32_t settled_value = settled_stamp_;
  if (options_.connectivity == Connectivity::Four) {
    const std::uint32_t* dist = dist_four_.data();
    detail::walkBack(*passable_, Connectivity::Four, start_, goal, out,
                     [stamp, dist, settled_value](std::size_t n, std::size_t current, int) {
                       return stamp[n] == settled_value && dist[n] + 1 == dist[current];
                     });
  } else {
    const double* dist = dist_eight_.data();
    detail::walkBack(*passable_, Connectivity::Eight, start_, goal, out,
                     [stamp, dist, settled_value](std::size_t n, std::size_t current, int k) {
                       return stamp[n] == settled_value &&
                              std::abs(dist[n] +
                                       stepCost(kNeighbourOffsets[static_cast<std::size_t>(k)]) -
                                       dist[current]) <= detail::kLengthEpsilon;
                     });
  }
}

}  // namespace scout::search
