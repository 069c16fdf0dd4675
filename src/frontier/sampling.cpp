#include "scout/frontier/sampling.hpp"

#include <algorithm>
#include <cstdint>
#include <utility>

#include "scout/core/error.hpp"

namespace scout {

void SamplingParams::validate() const {
  requireInRange("N", n, 1, 4096);
  requireInRange("k", k, 0, n);
}

namespace {

// Squared distance, then row-major position: plain integers, so the sort does no
// arithmetic in its comparisons.
using DistanceKey = std::pair<std::uint64_t, std::uint64_t>;

DistanceKey distanceKey(Cell c, Cell agent) {
  const auto dx = static_cast<std::int64_t>(c.x - agent.x);
  const auto dy = static_cast<std::int64_t>(c.y - agent.y);
  return {static_cast<std::uint64_t>(dx * dx + dy * dy),
          (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.y)) << 32) |
              static_cast<std::uint32_t>(c.x)};
}

}  // namespace

void sampleFrontier(std::vector<Cell>& frontier, Cell agent, const SamplingParams& params, Rng& rng,
                    std::vector<Cell>& chosen) {
  thread_local std::vector<DistanceKey> keys;
  keys.clear();
  for (const Cell c : frontier) keys.push_back(distanceKey(c, agent));
  // The rest keeps distance order too, so that the draws below do not depend on
  // how the frontier was listed.
  std::sort(keys.begin(), keys.end());
  for (std::size_t i = 0; i < keys.size(); ++i) {
    frontier[i] = Cell{static_cast<int>(keys[i].second & 0xFFFFFFFFu),
                       static_cast<int>(keys[i].second >> 32)};
  }
  const auto n = static_cast<std::size_t>(params.n);
  const auto k = static_cast<std::size_t>(params.k);
  chosen.clear();
  if (frontier.size() <= n) {
    chosen.assign(frontier.begin(), frontier.end());
    return;
  }
  chosen.assign(frontier.begin(), frontier.begin() + static_cast<long>(k));
  const std::size_t rest = frontier.size() - k;
  for (std::size_t i = 0; i < n - k; ++i) {
    const std::size_t j = i + rng.index(rest - i);
    std::swap(frontier[k + i], frontier[k + j]);
    chosen.push_back(frontier[k + i]);
  }
}

std::vector<Cell> sampleFrontier(std::vector<Cell>& frontier, Cell agent,
                                 const SamplingParams& params, Rng& rng) {
  std::vector<Cell> chosen;
  sampleFrontier(frontier, agent, params, rng, chosen);
  return chosen;
}

}  // namespace scout
