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

void scalars(const Belief& belief, const Candidate& c, std::size_t unknown_after, float* out) {
  const int w = belief.width();
  const int h = belief.height();
  const double side = std::max(w, h);
  const Cell a = c.path.empty() ? c.point : c.path.front();
  out[0] = static_cast<float>(c.h1 / 100.0);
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
// step costs the same on every map size.
void decisionRelative(std::span<const Candidate> candidates, std::size_t i, bool any_reachable,
                      float* out) {
  const auto compared = [&](const Candidate& c) { return c.reachable || !any_reachable; };
  const auto utility = [](const Candidate& c) { return c.h1 - 15.0 * c.h2; };
  const auto distance = [](Cell a, Cell b) { return std::hypot(a.x - b.x, a.y - b.y); };
  const Candidate& me = candidates[i];
  const Cell from = me.path.empty() ? me.point : me.path.front();
  double max_h1 = me.h1, min_h2 = me.h2, max_u = utility(me);
  int others = 0, better = 0;
  double nearest = 0, sum_from_p = 0, sum_from_a = 0;
  for (std::size_t j = 0; j < candidates.size(); ++j) {
    const Candidate& c = candidates[j];
    if (!compared(c)) continue;
    max_h1 = std::max(max_h1, c.h1);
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
  out[0] = static_cast<float>((me.h1 - max_h1) / 100.0);
  out[1] = static_cast<float>((me.h2 - min_h2) / 100.0);
  out[2] = static_cast<float>((utility(me) - max_u) / 100.0);
  out[3] = others > 0 ? static_cast<float>(static_cast<double>(better) / others) : 0.0f;
  out[4] = static_cast<float>(nearest / 100.0);
  out[5] = others > 0 ? static_cast<float>((sum_from_p - sum_from_a) / others / 100.0) : 0.0f;
}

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
      scalars(belief, candidates[i], unknown_now - candidates[i].newly_explored.size(), f);
      std::fill(f + kCostToGoScalars, f + kCostToGoFeatures, 0.0f);
    }
    return;
  }
  const std::size_t stride = static_cast<std::size_t>(w) + 1;
  unknown_.assign(stride * (static_cast<std::size_t>(h) + 1), 0);
  occupied_.assign(unknown_.size(), 0);
  const Mask& mask = belief.mask();
  for (int y = 0; y < h; ++y) {
    std::int32_t row_unknown = 0;
    std::int32_t row_occupied = 0;
    for (int x = 0; x < w; ++x) {
      const Cell c{x, y};
      row_unknown += mask(c) == 0;
      row_occupied += belief.knownOccupied(c);
      const std::size_t at = (static_cast<std::size_t>(y) + 1) * stride + x + 1;
      unknown_[at] = unknown_[at - stride] + row_unknown;
      occupied_[at] = occupied_[at - stride] + row_occupied;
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
  if (views.decision) {  // 4-connected regions of unknown cells, labelled once
    region_.assign(cells, -1);
    region_size_.clear();
    for (std::size_t seed = 0; seed < cells; ++seed) {
      if (mask[seed] != 0 || region_[seed] >= 0) continue;
      const auto label = static_cast<std::int32_t>(region_size_.size());
      queue_.assign(1, static_cast<std::uint32_t>(seed));
      region_[seed] = label;
      for (std::size_t head = 0; head < queue_.size(); ++head) {
        const std::uint32_t at = queue_[head];
        const int x = static_cast<int>(at % static_cast<std::uint32_t>(w));
        const int y = static_cast<int>(at / static_cast<std::uint32_t>(w));
        const auto visit = [&](int nx, int ny) {
          if (nx < 0 || ny < 0 || nx >= w || ny >= h) return;
          const std::size_t n = static_cast<std::size_t>(ny) * static_cast<std::size_t>(w) +
                                static_cast<std::size_t>(nx);
          if (mask[n] != 0 || region_[n] >= 0) return;
          region_[n] = label;
          queue_.push_back(static_cast<std::uint32_t>(n));
        };
        visit(x - 1, y);
        visit(x + 1, y);
        visit(x, y - 1);
        visit(x, y + 1);
      }
      region_size_.push_back(static_cast<std::int32_t>(queue_.size()));
    }
    region_seen_.assign(region_size_.size(), -1);
  }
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
    scalars(belief, c, unknown_now - c.newly_explored.size(), f);
    std::fill(&fresh[0][0], &fresh[0][0] + 3 * kBlocks, 0);
    for (const std::uint32_t index : c.newly_explored) {
      const int x = static_cast<int>(index % static_cast<std::uint32_t>(w));
      const int y = static_cast<int>(index / static_cast<std::uint32_t>(w));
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
    decisionRelative(candidates, i, any_reachable, decision);
    int unknown_in_window[2];
    std::int64_t touched = 0;
    int fresh_in_window[2] = {0, 0};
    for (const std::uint32_t index : c.newly_explored) {
      const int x = static_cast<int>(index % static_cast<std::uint32_t>(w));
      const int y = static_cast<int>(index / static_cast<std::uint32_t>(w));
      for (int k = 0; k < 2; ++k) {
        fresh_in_window[k] +=
            std::abs(x - c.point.x) <= kWindowHalf[k] && std::abs(y - c.point.y) <= kWindowHalf[k];
      }
      const std::int32_t r = region_[index];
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
                               std::span<float> out) {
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
    scalars(belief, c, unknown_after, f);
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
    decisionRelative(candidates, i, any_reachable, decision);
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
