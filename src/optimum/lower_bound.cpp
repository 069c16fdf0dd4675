#include "scout/optimum/lower_bound.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <numeric>
#include <vector>

#include "scout/core/error.hpp"

namespace scout::optimum {

void LowerBoundParams::validate() const {
  lp_params.validate();
  requireInRange<std::int64_t>("max_witnesses", max_witnesses, 0, 100000);
}

namespace {

constexpr std::int64_t kFar = std::numeric_limits<std::int32_t>::max();

// The targets a walk must newly explore: those the start's scan misses (free
// ones only when done_unexplored > 0).
std::vector<std::uint8_t> requiredTargets(const CoverageProblem& p) {
  std::vector<std::uint8_t> required(p.targetCount(), 1);
  for (const std::uint32_t t : p.seen(p.startVertex(), kInitialHeadingSlot)) required[t] = 0;
  if (p.target().done_unexplored > 0) {
    for (std::size_t t = 0; t < p.targetCount(); ++t) {
      if (!p.targetFree(t)) required[t] = 0;
    }
  }
  return required;
}

// Of `values`, the one with `skip` larger ones before it (0 when too few).
std::int64_t kthLargest(std::vector<std::int64_t> values, std::size_t skip) {
  if (values.size() <= skip) return 0;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(skip), values.end(),
                   std::greater<>());
  return values[skip];
}

std::int64_t areaBound(const CoverageProblem& p, const std::vector<std::uint8_t>& required) {
  const std::size_t need_total =
      static_cast<std::size_t>(std::count(required.begin(), required.end(), std::uint8_t{1}));
  const std::size_t k = p.target().done_unexplored;
  if (need_total <= k) return 0;
  const std::size_t need = need_total - k;
  std::vector<std::uint8_t> before(p.targetCount(), 0);
  std::size_t most = 0;
  for (std::size_t v = 0; v < p.vertexCount(); ++v) {
    for (const std::uint32_t t : p.seenAlways(v)) before[t] = 1;
    for (const CoverageProblem::Move m : p.moves(v)) {
      std::size_t gain = 0;
      for (const std::uint32_t t : p.seen(m.to, m.slot)) gain += required[t] != 0 && before[t] == 0;
      most = std::max(most, gain);
    }
    for (const std::uint32_t t : p.seenAlways(v)) before[t] = 0;
  }
  if (most == 0) return 0;
  return static_cast<std::int64_t>((need + most - 1) / most);
}

}  // namespace

LowerBound lowerBound(const CoverageProblem& p, const LowerBoundParams& params) {
  params.validate();
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  LowerBound lb;
  if (!p.feasible()) return lb;
  const std::vector<std::uint8_t> required = requiredTargets(p);
  const std::size_t k = p.target().done_unexplored;

  // Seeing regions S_t: the vertices whose scan (some heading) explores t.
  std::vector<std::size_t> region_begin(p.targetCount() + 1, 0);
  for (std::size_t v = 0; v < p.vertexCount(); ++v) {
    for (const std::uint32_t t : p.seenAny(v)) ++region_begin[t + 1];
  }
  std::partial_sum(region_begin.begin(), region_begin.end(), region_begin.begin());
  std::vector<std::uint32_t> region(region_begin.back());
  {
    std::vector<std::size_t> fill(region_begin.begin(), region_begin.end() - 1);
    for (std::size_t v = 0; v < p.vertexCount(); ++v) {
      for (const std::uint32_t t : p.seenAny(v)) region[fill[t]++] = static_cast<std::uint32_t>(v);
    }
  }

  // (a) The farthest region: t is first explored at a vertex of S_t.
  const std::uint32_t start[] = {p.startVertex()};
  const std::vector<std::int32_t> from_start = p.stepDistances(start);
  std::vector<std::int64_t> region_distance(p.targetCount(), kFar);
  std::vector<std::int64_t> needed;
  for (std::size_t t = 0; t < p.targetCount(); ++t) {
    for (std::size_t i = region_begin[t]; i < region_begin[t + 1]; ++i) {
      region_distance[t] = std::min<std::int64_t>(region_distance[t], from_start[region[i]]);
    }
    if (required[t] != 0 && region_distance[t] < kFar) needed.push_back(region_distance[t]);
  }
  lb.farthest = kthLargest(needed, k);

  // (b) The area: each step newly explores at most the largest gain of a move.
  lb.area = areaBound(p, required);

  // (c) A spanning tree over the start and disjoint witness regions, with the
  // fewest steps between two regions as edge weights (end rule k = 0 only).
  if (k == 0 && params.max_witnesses > 0) {
    std::vector<std::uint32_t> order;
    for (std::size_t t = 0; t < p.targetCount(); ++t) {
      if (required[t] != 0) order.push_back(static_cast<std::uint32_t>(t));
    }
    // Small regions first: cells few places see leave the widest gaps.
    std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
      return region_begin[a + 1] - region_begin[a] < region_begin[b + 1] - region_begin[b];
    });
    std::vector<std::uint8_t> taken(p.vertexCount(), 0);
    std::vector<std::uint32_t> witnesses;
    for (const std::uint32_t t : order) {
      if (static_cast<std::int64_t>(witnesses.size()) >= params.max_witnesses) break;
      bool free_region = true;
      for (std::size_t i = region_begin[t]; i < region_begin[t + 1] && free_region; ++i) {
        free_region = taken[region[i]] == 0;
      }
      if (!free_region) continue;
      for (std::size_t i = region_begin[t]; i < region_begin[t + 1]; ++i) taken[region[i]] = 1;
      witnesses.push_back(t);
    }
    lb.witnesses = witnesses.size();
    // Node 0 is the start, node i + 1 witness i. Prim's algorithm, with one
    // breadth-first search from each region as its node joins the tree.
    const std::size_t m = witnesses.size() + 1;
    std::vector<std::int64_t> key(m, kFar);
    std::vector<std::uint8_t> in_tree(m, 0);
    key[0] = 0;
    std::int64_t total = 0;
    for (std::size_t round = 0; round < m; ++round) {
      std::size_t u = m;
      for (std::size_t i = 0; i < m; ++i) {
        if (in_tree[i] == 0 && (u == m || key[i] < key[u])) u = i;
      }
      if (key[u] >= kFar) break;  // unreachable regions add nothing
      in_tree[u] = 1;
      total += key[u];
      std::vector<std::uint32_t> sources;
      if (u == 0) {
        sources.push_back(p.startVertex());
      } else {
        const std::uint32_t t = witnesses[u - 1];
        sources.assign(region.begin() + static_cast<std::ptrdiff_t>(region_begin[t]),
                       region.begin() + static_cast<std::ptrdiff_t>(region_begin[t + 1]));
      }
      const std::vector<std::int32_t> dist = p.stepDistances(sources);
      for (std::size_t i = 1; i < m; ++i) {
        if (in_tree[i] != 0) continue;
        const std::uint32_t t = witnesses[i - 1];
        for (std::size_t j = region_begin[t]; j < region_begin[t + 1]; ++j) {
          if (dist[region[j]] >= 0) key[i] = std::min<std::int64_t>(key[i], dist[region[j]]);
        }
      }
    }
    lb.region_tree = total;
  }
  lb.combinatorial_time_s = std::chrono::duration<double>(Clock::now() - t0).count();

  // (d) The LP relaxation.
  if (params.lp) lb.lp = lpBound(p, params.lp_params);
  lb.steps = std::max({lb.farthest, lb.area, lb.region_tree, lb.lp.steps});
  lb.time_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return lb;
}

}  // namespace scout::optimum
