#include "scout/frontier/sampling.hpp"

#include <algorithm>

#include "scout/core/error.hpp"

namespace scout {

void SamplingParams::validate() const {
  requireInRange("N", n, 1, 4096);
  requireInRange("k", k, 0, n);
}

std::vector<Cell> sampleFrontier(std::vector<Cell>& frontier, Cell agent,
                                 const SamplingParams& params, Rng& rng) {
  const auto closer = [agent](Cell a, Cell b) {
    const long da = static_cast<long>(a.x - agent.x) * (a.x - agent.x) +
                    static_cast<long>(a.y - agent.y) * (a.y - agent.y);
    const long db = static_cast<long>(b.x - agent.x) * (b.x - agent.x) +
                    static_cast<long>(b.y - agent.y) * (b.y - agent.y);
    if (da != db) return da < db;
    return a.y != b.y ? a.y < b.y : a.x < b.x;
  };
  const auto n = static_cast<std::size_t>(params.n);
  const auto k = static_cast<std::size_t>(params.k);
  if (frontier.size() <= n) {
    std::sort(frontier.begin(), frontier.end(), closer);
    return frontier;
  }
  // Only the k nearest need a full order; the rest keeps distance order too, so
  // that the draws below do not depend on how the frontier was listed.
  std::sort(frontier.begin(), frontier.end(), closer);
  std::vector<Cell> chosen(frontier.begin(), frontier.begin() + static_cast<long>(k));
  const std::size_t rest = frontier.size() - k;
  for (std::size_t i = 0; i < n - k; ++i) {
    const std::size_t j = i + rng.index(rest - i);
    std::swap(frontier[k + i], frontier[k + j]);
    chosen.push_back(frontier[k + i]);
  }
  return chosen;
}

}  // namespace scout
