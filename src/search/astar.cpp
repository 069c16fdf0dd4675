#include "scout/search/astar.hpp"

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <string>
#include <utility>

#include "scout/core/error.hpp"
#include "scout/grid/motion.hpp"
#include "walk_back.hpp"

namespace scout::search {
namespace {

void validate(const SearchOptions& options) {
  if (options.connectivity != Connectivity::Four && options.connectivity != Connectivity::Eight) {
    throw ParameterError("connectivity", std::to_string(static_cast<int>(options.connectivity)),
                         "4 or 8");
  }
}

bool passableCell(const PassabilityGrid& passable, Cell c) {
  return passable.contains(c) && passable(c) != 0;
}

// Manhattan distance from the cell at row-major `index` (grid `width` wide) to `to`.
std::uint32_t manhattan(std::size_t index, std::size_t width, Cell to) {
  const auto y = static_cast<int>(index / width);
  const auto x = static_cast<int>(index - static_cast<std::size_t>(y) * width);
  return static_cast<std::uint32_t>(std::abs(x - to.x) + std::abs(y - to.y));
}

}  // namespace

AStar::AStar(SearchOptions options) : options_(options) { validate(options_); }

PathResult AStar::find(const PassabilityGrid& passable, Cell start, Cell goal) {
  PathResult result;
  find(passable, start, goal, result);
  return result;
}

void AStar::beginSearch(std::size_t cells) {
  const bool resized =
      options_.connectivity == Connectivity::Four ? four_.size() != cells : eight_.size() != cells;
  const bool wrapped = open_stamp_ >= std::numeric_limits<std::uint32_t>::max() - 6;
  if (resized || wrapped) {
    // Fresh buffers: stamp 0 never matches a search's stamps, which start at 2.
    if (options_.connectivity == Connectivity::Four) {
      four_.assign(cells, FourNode{});
    } else {
      eight_.assign(cells, EightNode{});
    }
    open_stamp_ = 0;
  }
  open_stamp_ += 3;
}

void AStar::find(const PassabilityGrid& passable, Cell start, Cell goal, PathResult& result) {
  result.path.clear();
  result.length = 0.0;
  expansions_ = 0;
  if (passable.size() >= std::numeric_limits<std::uint32_t>::max()) {
    throw ParameterError("grid cells", std::to_string(passable.size()), "fewer than 2^32 - 1");
  }
  if (!passableCell(passable, start)) {
    result.status = SearchStatus::StartBlocked;
    return;
  }
  if (!passableCell(passable, goal)) {
    result.status = SearchStatus::GoalBlocked;
    return;
  }
  result.status = SearchStatus::Found;
  if (start == goal) return;

  beginSearch(passable.size());
  const std::uint32_t closed = open_stamp_ + 1;
  const std::size_t goal_index = passable.index(goal);
  if (options_.connectivity == Connectivity::Four) {
    if (!searchFour(passable, start, goal)) {
      result.status = SearchStatus::NoPath;
      return;
    }
    const FourNode* node = four_.data();
    const std::uint32_t length = node[goal_index].g;
    result.length = static_cast<double>(length);
    const auto width = static_cast<std::size_t>(passable.width());
    detail::walkBack(passable, Connectivity::Four, start, goal, result.path,
                     [&, node, closed, length](std::size_t n, std::size_t current, int) {
                       const std::uint32_t g = node[current].g - 1;
                       if (node[n].stamp == closed) return node[n].g == g;
                       // Not settled: n's f is at least the length, so n can only
                       // be at distance g with f exactly the length; when every
                       // cell of that f is settled, it is not.
                       if (ties_settled_) return false;
                       return g + manhattan(n, width, goal) == length &&
                              onTiedPath(passable, start, goal, length,
                                         static_cast<std::uint32_t>(n));
                     });
  } else {
    if (!searchEight(passable, start, goal)) {
      result.status = SearchStatus::NoPath;
      return;
    }
    const EightNode* node = eight_.data();
    result.length = node[goal_index].g;
    detail::walkBack(passable, Connectivity::Eight, start, goal, result.path,
                     [node, closed](std::size_t n, std::size_t current, int k) {
                       return node[n].stamp == closed &&
                              detail::octileStepBefore(node[n].g, k, node[current].g);
                     });
  }
}

bool AStar::searchFour(const PassabilityGrid& passable, Cell start, Cell goal) {
  const auto width = static_cast<std::uint32_t>(passable.width());
  const auto height = static_cast<std::uint32_t>(passable.height());
  const std::uint8_t* p = passable.data();
  FourNode* node = four_.data();
  const std::uint32_t open = open_stamp_;
  const std::uint32_t closed = open_stamp_ + 1;
  const auto start_index = static_cast<std::uint32_t>(passable.index(start));
  const auto goal_index = static_cast<std::uint32_t>(passable.index(goal));
  const auto gx = static_cast<std::uint32_t>(goal.x);
  const auto gy = static_cast<std::uint32_t>(goal.y);

  bucket_now_.clear();
  bucket_next_.clear();
  node[start_index] = {0, open};
  bucket_now_.push_back(start_index);
  std::size_t expanded = 0;
  bool reached = false;

  // `toward`: the step reduces the Manhattan distance to the goal, so the child
  // keeps the parent's f; otherwise its f is two more.
  const auto relax = [&](std::uint32_t n, std::uint32_t gn, bool toward) {
    FourNode& child = node[n];
    if (child.stamp == closed || (child.stamp == open && child.g <= gn)) return;
    child = {gn, open};
    (toward ? bucket_now_ : bucket_next_).push_back(n);
  };

  ties_settled_ = false;
  std::size_t tie_budget = 0;  // expansions left for f = length after the goal
  for (;;) {
    if (reached && tie_budget == 0) break;
    if (bucket_now_.empty()) {
      if (reached) {
        ties_settled_ = true;  // every cell with f = length is settled
        break;
      }
      if (bucket_next_.empty()) break;
      std::swap(bucket_now_, bucket_next_);
      continue;
    }
    const std::uint32_t i = bucket_now_.back();
    bucket_now_.pop_back();
    if (node[i].stamp == closed) continue;  // superseded by a shorter entry
    node[i].stamp = closed;
    ++expanded;
    if (reached) --tie_budget;
    if (i == goal_index) {
      // Every cell with f below g(goal) is settled. The cells with f equal to
      // it that the walk back needs are either settled here, going on through
      // that f for as many expansions again (where walls make the ties few,
      // that settles them all), or decided on demand (onTiedPath), which is
      // cheaper where the ties fill open space.
      reached = true;
      tie_budget = expanded;
      continue;
    }
    const std::uint32_t y = i / width;
    const std::uint32_t x = i - y * width;
    const std::uint32_t gn = node[i].g + 1;
    if (y > 0 && p[i - width]) relax(i - width, gn, y > gy);
    if (x > 0 && p[i - 1]) relax(i - 1, gn, x > gx);
    if (x + 1 < width && p[i + 1]) relax(i + 1, gn, x < gx);
    if (y + 1 < height && p[i + width]) relax(i + width, gn, y < gy);
  }
  expansions_ = expanded;
  return reached;
}

// Cell n with f = length (were its distance length - h(n)) is on such a path
// when a neighbour is: either one a step farther from the goal with f = length
// (decided the same way, depth first), or one a step nearer with f = length - 2,
// which searchFour has settled. Every cell with f below the length is settled,
// so a cell searchFour left open with that distance has it exactly, and a cell
// farther from the start (Manhattan) than that distance is ruled out.
bool AStar::onTiedPath(const PassabilityGrid& passable, Cell start, Cell goal, std::uint32_t length,
                       std::uint32_t n) {
  const auto width = static_cast<std::uint32_t>(passable.width());
  const auto height = static_cast<std::uint32_t>(passable.height());
  const std::uint8_t* p = passable.data();
  FourNode* node = four_.data();
  const std::uint32_t open = open_stamp_;
  const std::uint32_t closed = open_stamp_ + 1;
  const std::uint32_t ruled_out = open_stamp_ + 2;
  const auto toGoal = [&](std::uint32_t i) { return manhattan(i, width, goal); };
  const auto toStart = [&](std::uint32_t i) { return manhattan(i, width, start); };
  // 1: at distance g (= length - toGoal) for sure, 0: not, -1: not known yet.
  const auto known = [&](std::uint32_t i, std::uint32_t g) -> int {
    FourNode& cell = node[i];
    if (cell.stamp == closed) return cell.g == g ? 1 : 0;
    if (cell.stamp == ruled_out) return 0;
    if (cell.stamp == open && cell.g <= g) {
      if (cell.g < g) return 0;
      cell.stamp = closed;
      return 1;
    }
    return toStart(i) > g ? 0 : -1;
  };
  const auto distanceOf = [&](std::uint32_t i) { return length - toGoal(i); };
  const int first = known(n, distanceOf(n));
  if (first >= 0) return first == 1;
  tied_stack_.clear();
  tied_stack_.emplace_back(n, 0);
  while (!tied_stack_.empty()) {
    const std::uint32_t c = tied_stack_.back().first;
    const std::uint8_t k = tied_stack_.back().second;
    if (k == 4) {
      node[c].stamp = ruled_out;
      tied_stack_.pop_back();
      continue;
    }
    tied_stack_.back().second = static_cast<std::uint8_t>(k + 1);
    const std::uint32_t y = c / width;
    const std::uint32_t x = c - y * width;
    std::uint32_t m = 0;
    if (k == 0) {
      if (y == 0) continue;
      m = c - width;
    } else if (k == 1) {
      if (x == 0) continue;
      m = c - 1;
    } else if (k == 2) {
      if (x + 1 >= width) continue;
      m = c + 1;
    } else {
      if (y + 1 >= height) continue;
      m = c + width;
    }
    if (p[m] == 0) continue;
    const std::uint32_t g = distanceOf(c) - 1;  // m's distance if it precedes c
    bool found = false;
    if (toGoal(m) < toGoal(c)) {
      found = node[m].stamp == closed && node[m].g == g;  // f = length - 2: settled
    } else {  // a step farther from the goal: f = length again
      const int r = known(m, g);
      if (r < 0) {
        tied_stack_.emplace_back(m, 0);
        ++expansions_;
        continue;
      }
      found = r == 1;
    }
    if (found) {
      // Every cell on the stack is one step beyond the next: all on the path.
      for (const auto& [cell, unused] : tied_stack_) node[cell] = {distanceOf(cell), closed};
      tied_stack_.clear();
      return true;
    }
  }
  return false;
}

bool AStar::searchEight(const PassabilityGrid& passable, Cell start, Cell goal) {
  const auto width = static_cast<std::uint32_t>(passable.width());
  const auto height = static_cast<std::uint32_t>(passable.height());
  const std::uint8_t* p = passable.data();
  EightNode* node = eight_.data();
  const std::uint32_t open = open_stamp_;
  const std::uint32_t closed = open_stamp_ + 1;
  const auto start_index = static_cast<std::uint32_t>(passable.index(start));
  const auto goal_index = static_cast<std::uint32_t>(passable.index(goal));
  const int gx = goal.x;
  const int gy = goal.y;
  const auto octile = [gx, gy](int x, int y) {
    const int dx = std::abs(x - gx);
    const int dy = std::abs(y - gy);
    const int lo = dx < dy ? dx : dy;
    const int hi = dx < dy ? dy : dx;
    return static_cast<double>(hi - lo) + kSqrt2 * static_cast<double>(lo);
  };

  // The open list. With the octile heuristic, a step changes f by 0, 2 - sqrt(2),
  // 2 sqrt(2) - 2, sqrt(2), 2 or 2 sqrt(2). Children with the parent's f go on a
  // stack (same_f_) and are expanded next: nothing open has a smaller f. The
  // others land at least 2 - sqrt(2) above the parent, more than a bucket's width
  // (1 / kBucketScale), so in a later bucket than the one being consumed, and at
  // most 2 sqrt(2) above the smallest open f, so the kBucketCount buckets of the
  // ring never alias. A bucket is sorted by f once, when its turn comes, and
  // receives nothing after that.
  for (auto& bucket : buckets_) bucket.clear();
  same_f_.clear();
  const auto bucketOf = [](double f) { return static_cast<std::uint64_t>(f * kBucketScale); };

  node[start_index] = {0.0, open};
  double f_now = octile(start.x, start.y);
  same_f_.push_back(start_index);
  std::uint64_t current_bucket = bucketOf(f_now);
  std::size_t position = 0;  // next entry of the current bucket
  std::size_t pending = 0;   // entries in buckets other than the current one
  std::size_t expanded = 0;
  double goal_g = std::numeric_limits<double>::infinity();

  double gi = 0.0;
  const auto relax = [&](std::uint32_t n, int nx, int ny, double cost) {
    EightNode& child = node[n];
    if (child.stamp == closed) return;
    const double gn = gi + cost;
    // Ties within rounding keep the first entry: no duplicate queue work.
    if (child.stamp == open && !(gn + detail::kLengthEpsilon < child.g)) return;
    child = {gn, open};
    const double fn = gn + octile(nx, ny);
    if (fn <= f_now + detail::kLengthEpsilon) {
      same_f_.push_back(n);
    } else {
      buckets_[bucketOf(fn) % kBucketCount].push_back(OpenEntry{fn, n});
      ++pending;
    }
  };

  for (;;) {
    std::uint32_t i = 0;
    if (!same_f_.empty()) {
      i = same_f_.back();
      same_f_.pop_back();
    } else {
      auto* bucket = &buckets_[current_bucket % kBucketCount];
      if (position == bucket->size()) {
        bucket->clear();
        if (pending == 0) break;
        do {
          ++current_bucket;
          bucket = &buckets_[current_bucket % kBucketCount];
        } while (bucket->empty());
        pending -= bucket->size();
        position = 0;
        std::sort(bucket->begin(), bucket->end(),
                  [](const OpenEntry& a, const OpenEntry& b) { return a.f < b.f; });
      }
      const OpenEntry entry = (*bucket)[position++];
      // Go on past the goal through every f equal to its length, so that every
      // cell on every shortest path is settled before the walk back.
      if (entry.f > goal_g + detail::kLengthEpsilon) break;
      i = entry.index;
      f_now = entry.f;
    }
    if (node[i].stamp == closed) continue;  // superseded by a shorter entry
    node[i].stamp = closed;
    ++expanded;
    gi = node[i].g;
    if (i == goal_index) {
      goal_g = gi;
      continue;
    }
    const std::uint32_t uy = i / width;
    const std::uint32_t ux = i - uy * width;
    const int x = static_cast<int>(ux);
    const int y = static_cast<int>(uy);
    const bool up = uy > 0 && p[i - width];
    const bool left = ux > 0 && p[i - 1];
    const bool right = ux + 1 < width && p[i + 1];
    const bool down = uy + 1 < height && p[i + width];
    if (up) relax(i - width, x, y - 1, 1.0);
    if (left) relax(i - 1, x - 1, y, 1.0);
    if (right) relax(i + 1, x + 1, y, 1.0);
    if (down) relax(i + width, x, y + 1, 1.0);
    if (up && left && p[i - width - 1]) relax(i - width - 1, x - 1, y - 1, kSqrt2);
    if (up && right && p[i - width + 1]) relax(i - width + 1, x + 1, y - 1, kSqrt2);
    if (down && left && p[i + width - 1]) relax(i + width - 1, x - 1, y + 1, kSqrt2);
    if (down && right && p[i + width + 1]) relax(i + width + 1, x + 1, y + 1, kSqrt2);
  }
  expansions_ = expanded;
  return goal_g < std::numeric_limits<double>::infinity();
}

}  // namespace scout::search
