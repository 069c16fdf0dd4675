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
    // Labels live on the padded layout of runFour's open cells (a blocked
    // border around the grid), so that the search indexes one array.
    const std::size_t padded_cells = static_cast<std::size_t>(passable_->width() + 2) *
                                     static_cast<std::size_t>(passable_->height() + 2);
    if (label_four_.size() != padded_cells) {
      label_four_.assign(padded_cells, 0);
      queue_.resize(cells);
      label_base_ = 0;
    }
    // Labels of earlier runs stay below the new base: base + distance < base +
    // cells + 1. Near the top of the range the labels are cleared instead.
    const auto span = static_cast<std::uint32_t>(cells) + 1;
    if (label_base_ >= std::numeric_limits<std::uint32_t>::max() - 2 * span) {
      std::fill(label_four_.begin(), label_four_.end(), 0);
      label_base_ = 0;
    }
    label_base_ += span;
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
  return runWith(passable, start, goals, nullptr);
}

std::size_t MultiGoalSearch::run(const PassabilityGrid& passable, Cell start,
                                 std::span<const Cell> goals, GoalListener& listener) {
  if (options_.connectivity != Connectivity::Four) {
    throw ParameterError("connectivity", "8", "4 for a search with a goal listener");
  }
  return runWith(passable, start, goals, &listener);
}

std::size_t MultiGoalSearch::runWith(const PassabilityGrid& passable, Cell start,
                                     std::span<const Cell> goals, GoalListener* listener) {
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
  if (listener != nullptr && std::find(goals_.begin(), goals_.end(), start) != goals_.end()) {
    label_four_[padded(start_index)] = label_base_;
    listener->goalSettled(start_index, 0);
  }
  if (remaining > 0) {
    if (options_.connectivity == Connectivity::Four) {
      if (runFour(start_index, remaining, listener)) {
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
    if (options_.connectivity == Connectivity::Four) {
      label_four_[padded(start_index)] = label_base_;
    } else {
      stamp_[start_index] = settled_stamp_;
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

bool MultiGoalSearch::runFour(std::uint32_t start_index, std::size_t remaining,
                              GoalListener* listener) {
  const PassabilityGrid& passable = *passable_;
  const auto width = static_cast<std::uint32_t>(passable.width());
  const auto height = static_cast<std::uint32_t>(passable.height());
  // The open cells in a copy with a blocked border: one load tells whether a
  // neighbour is inside, passable and not yet discovered (it is closed on
  // discovery), and whether it is a goal, with no bounds test.
  const std::uint32_t pw = width + 2;
  open_.resize(static_cast<std::size_t>(pw) * (height + 2));
  std::uint8_t* open = open_.data();
  std::fill(open, open + pw, 0);
  std::fill(open + static_cast<std::size_t>(pw) * (height + 1),
            open + static_cast<std::size_t>(pw) * (height + 2), 0);
  const std::uint8_t* p = passable.data();
  for (std::uint32_t y = 0; y < height; ++y) {
    std::uint8_t* row = open + static_cast<std::size_t>(y + 1) * pw;
    row[0] = 0;
    std::copy(p + static_cast<std::size_t>(y) * width, p + static_cast<std::size_t>(y + 1) * width,
              row + 1);
    row[width + 1] = 0;
  }
  constexpr std::uint8_t kGoal = 2;
  const auto padded = [pw, width](std::uint32_t i) { return i + pw + 1 + 2 * (i / width); };
  for (const std::uint32_t g : distinct_goals_) {
    open[padded(static_cast<std::uint32_t>(passable.index(goals_[g])))] = kGoal;
  }
  // Both indexed by the padded layout.
  std::uint32_t* label = label_four_.data();
  std::uint32_t* queue = queue_.data();
  const std::uint32_t base = label_base_;

  // Breadth-first, one layer at a time: a distance is final when first
  // assigned, so a cell counts as settled on discovery and the run can stop at
  // the last goal's discovery; every cell nearer than that goal has been
  // discovered by then.
  std::size_t head = 0;
  std::size_t tail = 0;
  label[padded(start_index)] = base;
  open[padded(start_index)] = 0;
  queue[tail++] = padded(start_index);
  // Whether every goal left is more than twice `radius` away: then one A* each
  // costs less than flooding on to them (checked every 16 layers from 32 on).
  const auto sx = static_cast<std::int64_t>(start_.x);
  const auto sy = static_cast<std::int64_t>(start_.y);
  const auto onlyFarGoalsLeft = [&](std::uint32_t radius) {
    for (const std::uint32_t g : distinct_goals_) {
      const Cell goal = goals_[g];
      if (label[padded(static_cast<std::uint32_t>(passable.index(goal)))] - base < label_span()) {
        continue;
      }
      if (std::abs(goal.x - sx) + std::abs(goal.y - sy) <= 2 * static_cast<std::int64_t>(radius)) {
        return false;
      }
    }
    return true;
  };
  bool all_found = false;
  for (std::uint32_t layer = 0; head < tail && !all_found; ++layer) {
    if (listener != nullptr) {
      if (!listener->wantsDistance(layer + 1)) break;
    } else if (layer >= 32 && layer % 16 == 0 && onlyFarGoalsLeft(layer)) {
      expansions_ = head;
      return true;
    }
    const std::uint32_t next_label = base + layer + 1;
    const std::size_t layer_end = tail;
    const auto visit = [&](std::uint32_t pn) {
      const std::uint8_t state = open[pn];
      if (state == 0) return false;
      open[pn] = 0;
      label[pn] = next_label;
      queue[tail++] = pn;
      if (state != kGoal) return false;
      if (listener != nullptr) {
        const std::uint32_t y = pn / pw - 1;
        listener->goalSettled(static_cast<std::size_t>(y) * width + (pn - (y + 1) * pw - 1),
                              layer + 1);
      }
      return --remaining == 0;
    };
    while (head < layer_end) {
      const std::uint32_t pi = queue[head++];
      if (visit(pi - pw) || visit(pi - 1) || visit(pi + 1) || visit(pi + pw)) {
        all_found = true;
        break;
      }
    }
  }
  expansions_ = head;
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
  if (options_.connectivity == Connectivity::Four) {
    return static_cast<double>(label_four_[padded(index)] - label_base_);
  }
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
  if (options_.connectivity == Connectivity::Four) {
    walkBackFour(goal, out);
    return;
  }
  const std::uint32_t* stamp = stamp_.data();
  const std::uint32_t settled_value = settled_stamp_;
  const double* dist = dist_eight_.data();
  detail::walkBack(*passable_, Connectivity::Eight, start_, goal, out,
                   [stamp, dist, settled_value](std::size_t n, std::size_t current, int k) {
                     return stamp[n] == settled_value &&
                            detail::octileStepBefore(dist[n], k, dist[current]);
                   });
}

void MultiGoalSearch::walkBackFour(Cell goal, std::vector<Cell>& out) const {
  // detail::walkBack's rule for 4-connected steps: the first neighbour in
  // kNeighbourOffsets order one step nearer. A neighbour labelled one less than
  // the current cell was discovered this run (labels of earlier runs lie below
  // the base, and the current cell is not the start), so it is passable and in
  // the grid. The labels' padded border is never labelled, so no bounds test.
  const PassabilityGrid& passable = *passable_;
  const auto pw = static_cast<std::size_t>(passable.width()) + 2;
  const std::uint32_t* label = label_four_.data();
  const std::size_t first = out.size();
  Cell current = goal;
  std::size_t index = padded(passable.index(goal));
  while (!(current == start_)) {
    out.push_back(current);
    const std::uint32_t wanted = label[index] - 1;
    if (label[index - pw] == wanted) {
      --current.y;
      index -= pw;
    } else if (label[index - 1] == wanted) {
      --current.x;
      --index;
    } else if (label[index + 1] == wanted) {
      ++current.x;
      ++index;
    } else if (label[index + pw] == wanted) {
      ++current.y;
      index += pw;
    } else {
      throw Error("search: no predecessor while walking back from " + std::to_string(goal.x) +
                  ", " + std::to_string(goal.y));
    }
  }
  std::reverse(out.begin() + static_cast<std::ptrdiff_t>(first), out.end());
}

}  // namespace scout::search
