#include "scout/learn/cost_to_go_features.hpp"

#include <algorithm>
#include <cmath>

#include "scout/core/error.hpp"

namespace scout::learn {

namespace {

constexpr int kSide = kCostToGoViewSide;
constexpr int kBlocks = kSide * kSide;

struct Rect {
  int x0, y0, x1, y1;  // [x0, x1) x [y0, y1)
  [[nodiscard]] int area() const { return (x1 - x0) * (y1 - y0); }
};

// Block (bx, by) of view v (0 local, 1 middle, 2 global) for point p.
Rect block(int v, int bx, int by, Cell p, int width, int height) {
  if (v == 2) {
    return Rect{bx * width / kSide, by * height / kSide, (bx + 1) * width / kSide,
                (by + 1) * height / kSide};
  }
  const int size = v == 0 ? 4 : 12;
  const int x0 = p.x - size * kSide / 2 + bx * size;
  const int y0 = p.y - size * kSide / 2 + by * size;
  return Rect{x0, y0, x0 + size, y0 + size};
}

void scalars(const Belief& belief, const Candidate& c, std::size_t unknown_after, double gain_scale,
             float* out) {
  const int w = belief.width();
  const int h = belief.height();
  const double side = std::max(w, h);
  const Cell a = c.path.empty() ? c.point : c.path.front();
  out[0] = static_cast<float>(c.h1 * gain_scale / 100.0);
  out[1] = static_cast<float>(c.h2 / side);
  out[2] = static_cast<float>((c.point.x - a.x) / side);
  out[3] = static_cast<float>((c.point.y - a.y) / side);
  out[4] = static_cast<float>(static_cast<double>(c.point.x) / w);
  out[5] = static_cast<float>(static_cast<double>(c.point.y) / h);
  out[6] = static_cast<float>(static_cast<double>(unknown_after) / (static_cast<double>(w) * h));
  out[7] = static_cast<float>(side / 100.0);
}

// Writes the two channels of one block from its counts.
void writeBlock(float* view, int block_index, int area, int unknown, int occupied) {
  const double a = area > 0 ? area : 1;
  view[block_index] = area > 0 ? static_cast<float>(unknown / a) : 0.0f;
  view[kBlocks + block_index] = area > 0 ? static_cast<float>(occupied / a) : 1.0f;
}

bool anyReachable(std::span<const Candidate> candidates) {
  return std::any_of(candidates.begin(), candidates.end(),
                     [](const Candidate& c) { return c.reachable; });
}

// Features 392 .. 397: the candidate against the others of its decision (the
// reachable ones, or all when none is). In steps, not shares of the map: a
// step costs the same on every map size. `hypotOf(dx, dy)` is
// std::hypot(dx, dy) for dx, dy >= 0 (the fast path looks it up).
template <class Distance>
void decisionRelative(std::span<const Candidate> candidates, std::size_t i, bool any_reachable,
                      double gain_scale, Distance&& hypotOf, float* out) {
  const auto compared = [&](const Candidate& c) { return c.reachable || !any_reachable; };
  const auto gain = [gain_scale](const Candidate& c) { return c.h1 * gain_scale; };
  const auto utility = [&](const Candidate& c) { return gain(c) - 15.0 * c.h2; };
  const auto distance = [&](Cell a, Cell b) {
    return hypotOf(std::abs(a.x - b.x), std::abs(a.y - b.y));
  };
  const Candidate& me = candidates[i];
  const Cell from = me.path.empty() ? me.point : me.path.front();
  double max_h1 = gain(me), min_h2 = me.h2, max_u = utility(me);
  int others = 0, better = 0;
  double nearest = 0, sum_from_p = 0, sum_from_a = 0;
  for (std::size_t j = 0; j < candidates.size(); ++j) {
    const Candidate& c = candidates[j];
    if (!compared(c)) continue;
    max_h1 = std::max(max_h1, gain(c));
    min_h2 = std::min(min_h2, c.h2);
    max_u = std::max(max_u, utility(c));
    if (j == i) continue;
    ++others;
    better += utility(c) > utility(me);
    const double d = distance(me.point, c.point);
    nearest = others == 1 ? d : std::min(nearest, d);
    sum_from_p += d;
    sum_from_a += distance(from, c.point);
  }
  out[0] = static_cast<float>((gain(me) - max_h1) / 100.0);
  out[1] = static_cast<float>((me.h2 - min_h2) / 100.0);
  out[2] = static_cast<float>((utility(me) - max_u) / 100.0);
  out[3] = others > 0 ? static_cast<float>(static_cast<double>(better) / others) : 0.0f;
  out[4] = static_cast<float>(nearest / 100.0);
  out[5] = others > 0 ? static_cast<float>((sum_from_p - sum_from_a) / others / 100.0) : 0.0f;
}

// The cells of a candidate's newly_explored indices, which increase: the row
// is carried from one index to the next, where a division per cell was a
// tenth of the decision features' time.
class NewCellRows {
 public:
  NewCellRows(std::span<const std::uint32_t> indices, int width)
      : width_(static_cast<std::uint32_t>(width)),
        row_(indices.empty() ? 0 : indices.front() / width_),
        row_start_(row_ * width_) {}
  Cell cell(std::uint32_t index) {
    while (index >= row_start_ + width_) {
      ++row_;
      row_start_ += width_;
    }
    return Cell{static_cast<int>(index - row_start_), static_cast<int>(row_)};
  }

 private:
  std::uint32_t width_;
  std::uint32_t row_;
  std::uint32_t row_start_;
};

constexpr int kWindowHalf[2] = {8, 24};  // features 398, 399: windows of 17 and 49 cells

// Features 398 .. 401 from the unknown counts of the two windows after the
// scan and the size of the unknown regions the scan leaves.
void writeLeftovers(const int unknown_in_window[2], std::int64_t leftover, float* out) {
  for (int k = 0; k < 2; ++k) {
    const double side = 2 * kWindowHalf[k] + 1;
    out[k] = static_cast<float>(unknown_in_window[k] / (side * side));
  }
  out[2] = static_cast<float>(static_cast<double>(leftover) / 1000.0);
  out[3] = static_cast<float>(std::log1p(static_cast<double>(leftover)) / 10.0);
}

void requireFeatureSpace(std::size_t candidates, std::size_t values) {
  requireSize("cost-to-go features", values, candidates * kCostToGoFeatures);
}

}  // namespace

CostToGoViews viewsOfInputs(std::span<const int> inputs) {
  CostToGoViews views{{false, false, false}, false};
  for (const int k : inputs) {
    if (k >= kCostToGoScalars && k < kCostToGoViewFeatures) {
      views.view[(k - kCostToGoScalars) / (2 * kBlocks)] = true;
    } else if (k >= kCostToGoViewFeatures && k < kCostToGoFeatures) {
      views.decision = true;
    }
  }
  return views;
}

// The 4-connected regions of unknown cells, labelled once per decision: the
// runs of unknown cells along each row, joined with the runs of the row above
// that share a column (union-find). A flood fill did the same with a queue
// entry and four neighbour tests per cell, a fifth of a decision's features.
void CostToGoFeatures::labelUnknownRegions(const Mask& mask, int w, int h) {
  region_.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), -1);
  run_begin_.clear();
  run_end_.clear();
  run_region_.clear();
  const auto root = [this](std::int32_t r) {
    while (run_region_[static_cast<std::size_t>(r)] != r) {
      auto& parent = run_region_[static_cast<std::size_t>(r)];
      parent = run_region_[static_cast<std::size_t>(parent)];  // path halving
      r = parent;
    }
    return r;
  };
  std::size_t above_begin = 0;
  std::size_t above_end = 0;
  for (int y = 0; y < h; ++y) {
    const std::size_t row = static_cast<std::size_t>(y) * static_cast<std::size_t>(w);
    const std::size_t row_begin = run_begin_.size();
    std::size_t above = above_begin;
    for (int x = 0; x < w;) {
      if (mask[row + static_cast<std::size_t>(x)] != 0) {
        ++x;
        continue;
      }
      const auto run = static_cast<std::int32_t>(run_begin_.size());
      const int begin = x;
      for (; x < w && mask[row + static_cast<std::size_t>(x)] == 0; ++x) {
        region_[row + static_cast<std::size_t>(x)] = run;
      }
      run_begin_.push_back(begin);
      run_end_.push_back(x);
      run_region_.push_back(run);
      // Runs above that end before this one begins touch no later run either.
      while (above < above_end && run_end_[above] <= begin) ++above;
      for (std::size_t a = above; a < above_end && run_begin_[a] < x; ++a) {
        const std::int32_t mine = root(run);
        const std::int32_t theirs = root(static_cast<std::int32_t>(a));
        if (mine != theirs)
          run_region_[static_cast<std::size_t>(std::max(mine, theirs))] = std::min(mine, theirs);
      }
    }
    above_begin = row_begin;
    above_end = run_begin_.size();
  }
  // Every run points at its region's root, and the root holds the size.
  region_size_.assign(run_begin_.size(), 0);
  for (std::size_t r = 0; r < run_begin_.size(); ++r) {
    run_region_[r] = root(static_cast<std::int32_t>(r));
    region_size_[static_cast<std::size_t>(run_region_[r])] += run_end_[r] - run_begin_[r];
  }
  region_seen_.assign(run_begin_.size(), -1);
}

void CostToGoFeatures::setGainScale(double scale) {
  if (!(scale > 0 && std::isfinite(scale))) {
    throw ParameterError("gain scale", std::to_string(scale), "a finite number > 0");
  }
  gain_scale_ = scale;
}

void CostToGoFeatures::compute(const Belief& belief, std::span<const Candidate> candidates,
                               std::span<float> out, CostToGoViews views) {
  requireFeatureSpace(candidates.size(), out.size());
  const int w = belief.width();
  const int h = belief.height();
  // Unknown cells now: the mask's zeros.
  const std::size_t unknown_now =
      static_cast<std::size_t>(w) * static_cast<std::size_t>(h) - belief.exploredCount();
  if (!views.any()) {
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      float* f = out.data() + i * kCostToGoFeatures;
      scalars(belief, candidates[i], unknown_now - candidates[i].newly_explored.size(), gain_scale_,
              f);
      std::fill(f + kCostToGoScalars, f + kCostToGoFeatures, 0.0f);
    }
    return;
  }
  const bool any_view = views.view[0] || views.view[1] || views.view[2];
  const std::size_t stride = static_cast<std::size_t>(w) + 1;
  const Mask& mask = belief.mask();
  // The occupied table only serves the views; the decision features read the
  // unknown one alone.
  unknown_.assign(stride * (static_cast<std::size_t>(h) + 1), 0);
  occupied_.assign(any_view ? unknown_.size() : 0, 0);
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* mask_row =
        mask.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(w);
    std::int32_t row_unknown = 0;
    std::int32_t row_occupied = 0;
    for (int x = 0; x < w; ++x) {
      const Cell c{x, y};
      row_unknown += mask_row[x] == 0;
      const std::size_t at = (static_cast<std::size_t>(y) + 1) * stride + x + 1;
      unknown_[at] = unknown_[at - stride] + row_unknown;
      if (any_view) {
        row_occupied += belief.knownOccupied(c);
        occupied_[at] = occupied_[at - stride] + row_occupied;
      }
    }
  }
  const auto sum = [&](const std::vector<std::int32_t>& table, const Rect& r) {
    const std::size_t x0 = static_cast<std::size_t>(std::clamp(r.x0, 0, w));
    const std::size_t x1 = static_cast<std::size_t>(std::clamp(r.x1, 0, w));
    const std::size_t y0 = static_cast<std::size_t>(std::clamp(r.y0, 0, h));
    const std::size_t y1 = static_cast<std::size_t>(std::clamp(r.y1, 0, h));
    if (x1 <= x0 || y1 <= y0) return std::pair<int, int>{0, 0};
    const int inside = static_cast<int>((x1 - x0) * (y1 - y0));
    return std::pair<int, int>{table[y1 * stride + x1] - table[y0 * stride + x1] -
                                   table[y1 * stride + x0] + table[y0 * stride + x0],
                               inside};
  };
  const std::size_t cells = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  const bool any_reachable = anyReachable(candidates);
  // std::hypot of the candidates' offsets, looked up: a decision of N
  // candidates needs 2 N^2 of them, and hypot was a tenth of the learned
  // planner's decision. The table (offsets up to the map's size, filled on
  // first use) lives as long as the map keeps its size; maps of over
  // kMaxDistanceCells cells call hypot directly, and only the decision
  // features need it.
  const bool memo = views.decision && cells <= kMaxDistanceCells;
  if (memo && (distance_width_ != w || distance_.size() != cells)) {
    distance_.assign(cells, -1.0);
    distance_width_ = w;
  }
  const auto distance = [&](int dx, int dy) {
    if (!memo) return std::hypot(dx, dy);
    double& d = distance_[static_cast<std::size_t>(dy) * static_cast<std::size_t>(w) +
                          static_cast<std::size_t>(dx)];
    if (d < 0) d = std::hypot(dx, dy);
    return d;
  };
  if (views.decision) labelUnknownRegions(mask, w, h);
  // The global view's blocks by column and row.
  std::vector<int> column_block(static_cast<std::size_t>(w)),
      row_block(static_cast<std::size_t>(h));
  for (int b = 0; b < kSide; ++b) {
    for (int x = b * w / kSide; x < (b + 1) * w / kSide; ++x)
      column_block[static_cast<std::size_t>(x)] = b;
    for (int y = b * h / kSide; y < (b + 1) * h / kSide; ++y)
      row_block[static_cast<std::size_t>(y)] = b;
  }
  int fresh[3][kBlocks];
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const Candidate& c = candidates[i];
    float* f = out.data() + i * kCostToGoFeatures;
    scalars(belief, c, unknown_now - c.newly_explored.size(), gain_scale_, f);
    if (any_view) std::fill(&fresh[0][0], &fresh[0][0] + 3 * kBlocks, 0);
    // Only the views count the newly explored cells by block.
    const std::span<const std::uint32_t> block_cells =
        any_view ? std::span<const std::uint32_t>(c.newly_explored)
                 : std::span<const std::uint32_t>();
    NewCellRows block_rows(block_cells, w);
    for (const std::uint32_t index : block_cells) {
      const auto [x, y] = block_rows.cell(index);
      for (int v = 0; v < 2; ++v) {
        if (!views.view[v]) continue;
        const int size = v == 0 ? 4 : 12;
        const int dx = x - (c.point.x - size * kSide / 2);
        const int dy = y - (c.point.y - size * kSide / 2);
        if (dx < 0 || dy < 0 || dx >= size * kSide || dy >= size * kSide) continue;
        ++fresh[v][(dy / size) * kSide + dx / size];
      }
      if (views.view[2]) {
        ++fresh[2][row_block[static_cast<std::size_t>(y)] * kSide +
                   column_block[static_cast<std::size_t>(x)]];
      }
    }
    for (int v = 0; v < 3; ++v) {
      float* view = f + kCostToGoScalars + v * 2 * kBlocks;
      if (!views.view[v]) {
        std::fill(view, view + 2 * kBlocks, 0.0f);
        continue;
      }
      for (int by = 0; by < kSide; ++by) {
        for (int bx = 0; bx < kSide; ++bx) {
          const Rect r = block(v, bx, by, c.point, w, h);
          const auto [unknown, inside] = sum(unknown_, r);
          const int occupied = sum(occupied_, r).first;
          const int b = by * kSide + bx;
          writeBlock(view, b, r.area(), unknown - fresh[v][b], occupied + r.area() - inside);
        }
      }
    }
    float* decision = f + kCostToGoViewFeatures;
    if (!views.decision) {
      std::fill(decision, decision + kCostToGoDecisionFeatures, 0.0f);
      continue;
    }
    decisionRelative(candidates, i, any_reachable, gain_scale_, distance, decision);
    int unknown_in_window[2];
    std::int64_t touched = 0;
    int fresh_in_window[2] = {0, 0};
    NewCellRows rows(c.newly_explored, w);
    for (const std::uint32_t index : c.newly_explored) {
      const auto [x, y] = rows.cell(index);
      for (int k = 0; k < 2; ++k) {
        fresh_in_window[k] +=
            std::abs(x - c.point.x) <= kWindowHalf[k] && std::abs(y - c.point.y) <= kWindowHalf[k];
      }
      const std::int32_t r = run_region_[static_cast<std::size_t>(region_[index])];
      if (region_seen_[static_cast<std::size_t>(r)] != static_cast<std::int32_t>(i)) {
        region_seen_[static_cast<std::size_t>(r)] = static_cast<std::int32_t>(i);
        touched += region_size_[static_cast<std::size_t>(r)];
      }
    }
    for (int k = 0; k < 2; ++k) {
      const int half = kWindowHalf[k];
      const Rect window{c.point.x - half, c.point.y - half, c.point.x + half + 1,
                        c.point.y + half + 1};
      unknown_in_window[k] = sum(unknown_, window).first - fresh_in_window[k];
    }
    writeLeftovers(unknown_in_window, touched - static_cast<std::int64_t>(c.newly_explored.size()),
                   decision + 6);
  }
}

void referenceCostToGoFeatures(const Belief& belief, std::span<const Candidate> candidates,
                               std::span<float> out, double gain_scale) {
  requireFeatureSpace(candidates.size(), out.size());
  const bool any_reachable = anyReachable(candidates);
  const int w = belief.width();
  const int h = belief.height();
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const Candidate& c = candidates[i];
    Mask temp = belief.mask();
    for (const std::uint32_t index : c.newly_explored) temp[index] = 1;
    std::size_t unknown_after = 0;
    for (std::size_t k = 0; k < temp.size(); ++k) unknown_after += temp[k] == 0;
    float* f = out.data() + i * kCostToGoFeatures;
    scalars(belief, c, unknown_after, gain_scale, f);
    for (int v = 0; v < 3; ++v) {
      float* view = f + kCostToGoScalars + v * 2 * kBlocks;
      for (int by = 0; by < kSide; ++by) {
        for (int bx = 0; bx < kSide; ++bx) {
          const Rect r = block(v, bx, by, c.point, w, h);
          int unknown = 0;
          int occupied = 0;
          for (int y = r.y0; y < r.y1; ++y) {
            for (int x = r.x0; x < r.x1; ++x) {
              const Cell cell{x, y};
              if (!temp.contains(cell)) {
                ++occupied;
              } else if (temp(cell) == 0) {
                ++unknown;
              } else if (belief.knownOccupied(cell)) {
                ++occupied;
              }
            }
          }
          writeBlock(view, by * kSide + bx, r.area(), unknown, occupied);
        }
      }
    }
    float* decision = f + kCostToGoViewFeatures;
    decisionRelative(
        candidates, i, any_reachable, gain_scale, [](int dx, int dy) { return std::hypot(dx, dy); },
        decision);
    int unknown_in_window[2] = {0, 0};
    for (int k = 0; k < 2; ++k) {
      for (int y = c.point.y - kWindowHalf[k]; y <= c.point.y + kWindowHalf[k]; ++y) {
        for (int x = c.point.x - kWindowHalf[k]; x <= c.point.x + kWindowHalf[k]; ++x) {
          unknown_in_window[k] += temp.contains(Cell{x, y}) && temp(Cell{x, y}) == 0;
        }
      }
    }
    // Flood every unknown region (before the scan) that holds a cell the scan explores.
    std::vector<char> seen(temp.size(), 0);
    std::int64_t touched = 0;
    const Mask& mask = belief.mask();
    for (const std::uint32_t index : c.newly_explored) {
      if (seen[index]) continue;
      std::vector<Cell> stack{Cell{static_cast<int>(index % static_cast<std::uint32_t>(w)),
                                   static_cast<int>(index / static_cast<std::uint32_t>(w))}};
      seen[index] = 1;
      while (!stack.empty()) {
        const Cell at = stack.back();
        stack.pop_back();
        ++touched;
        for (const Cell n : {Cell{at.x - 1, at.y}, Cell{at.x + 1, at.y}, Cell{at.x, at.y - 1},
                             Cell{at.x, at.y + 1}}) {
          if (!mask.contains(n) || mask(n) != 0) continue;
          const std::size_t k = static_cast<std::size_t>(n.y) * static_cast<std::size_t>(w) +
                                static_cast<std::size_t>(n.x);
          if (seen[k]) continue;
          seen[k] = 1;
          stack.push_back(n);
        }
      }
    }
    writeLeftovers(unknown_in_window, touched - static_cast<std::int64_t>(c.newly_explored.size()),
                   decision + 6);
  }
}

}  // namespace scout::learn
