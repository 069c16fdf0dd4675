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

namespace {

// selectFrontierSample on keys whose order is distance then row-major
// position; cellOf(key) gives the key's cell. Buffers are kept per thread and
// per key type: a decision allocates nothing here.
template <typename Key, typename CellOf>
void selectWithKeys(std::vector<Key>& keys, const SamplingParams& params, Rng& rng,
                    std::vector<Cell>& chosen, const CellOf& cellOf) {
  const auto n = static_cast<std::size_t>(params.n);
  const auto k = static_cast<std::size_t>(params.k);
  chosen.clear();
  if (keys.size() <= n) {
    std::sort(keys.begin(), keys.end());
    for (const Key& key : keys) chosen.push_back(cellOf(key));
    return;
  }
  // The reference shuffles the rest (ranks k .. size - 1 in distance order)
  // with a partial Fisher-Yates. The draws depend only on the sizes, so they
  // are replayed on ranks first: slot i of the rest holds rank k + i until a
  // swap moves another rank there (the few moved slots are kept in `moved`).
  const std::size_t rest = keys.size() - k;
  thread_local std::vector<std::pair<std::size_t, std::size_t>> moved;  // (slot, rank), a handful
  thread_local std::vector<std::size_t> drawn;  // ranks within the rest, in the order drawn
  thread_local std::vector<std::size_t> needed;
  moved.clear();
  drawn.clear();
  const auto rankAt = [](std::size_t slot) {
    for (const auto& [s, r] : moved) {
      if (s == slot) return r;
    }
    return slot;
  };
  const auto put = [](std::size_t slot, std::size_t rank) {
    for (auto& [s, r] : moved) {
      if (s == slot) {
        r = rank;
        return;
      }
    }
    moved.emplace_back(slot, rank);
  };
  for (std::size_t i = 0; i < n - k; ++i) {
    const std::size_t j = i + rng.index(rest - i);
    const std::size_t at_i = rankAt(i);
    const std::size_t at_j = rankAt(j);
    put(i, at_j);
    put(j, at_i);
    drawn.push_back(at_j);
  }
  // Select every needed rank: the k nearest and the drawn ones, largest first,
  // each selection narrowing the range of the next.
  needed.resize(drawn.size());
  for (std::size_t d = 0; d < drawn.size(); ++d) needed[d] = k + drawn[d];
  std::sort(needed.begin(), needed.end());
  auto end = keys.end();
  for (auto it = needed.rbegin(); it != needed.rend(); ++it) {
    const auto nth = keys.begin() + static_cast<std::ptrdiff_t>(*it);
    std::nth_element(keys.begin(), nth, end);
    end = nth;
  }
  if (k > 0) {
    const auto kth = keys.begin() + static_cast<std::ptrdiff_t>(k);
    if (kth < end) std::nth_element(keys.begin(), kth, end);
    std::sort(keys.begin(), kth);
  }
  for (std::size_t i = 0; i < k; ++i) chosen.push_back(cellOf(keys[i]));
  for (const std::size_t r : drawn) chosen.push_back(cellOf(keys[k + r]));
}

// Coordinates below 2^15 fit distance and position in one word:
// squared distance << 32 | y << 16 | x, in the same order as DistanceKey but
// compared in one instruction.
constexpr int kPackedLimit = 1 << 15;

}  // namespace

void selectFrontierSample(std::span<const Cell> frontier, Cell agent, const SamplingParams& params,
                          Rng& rng, std::vector<Cell>& chosen) {
  const auto inPackedRange = [](Cell c) {
    return c.x >= 0 && c.y >= 0 && c.x < kPackedLimit && c.y < kPackedLimit;
  };
  bool packed = inPackedRange(agent);
  if (packed) {
    thread_local std::vector<std::uint64_t> words;
    words.clear();
    for (const Cell c : frontier) {
      if (!inPackedRange(c)) {
        packed = false;
        break;
      }
      const auto dx = static_cast<std::int64_t>(c.x - agent.x);
      const auto dy = static_cast<std::int64_t>(c.y - agent.y);
      words.push_back((static_cast<std::uint64_t>(dx * dx + dy * dy) << 32) |
                      (static_cast<std::uint64_t>(c.y) << 16) | static_cast<std::uint64_t>(c.x));
    }
    if (packed) {
      selectWithKeys(words, params, rng, chosen, [](std::uint64_t word) {
        return Cell{static_cast<int>(word & 0xFFFFu), static_cast<int>((word >> 16) & 0xFFFFu)};
      });
      return;
    }
  }
  thread_local std::vector<DistanceKey> keys;
  keys.clear();
  for (const Cell c : frontier) keys.push_back(distanceKey(c, agent));
  selectWithKeys(keys, params, rng, chosen, [](const DistanceKey& key) {
    return Cell{static_cast<int>(key.second & 0xFFFFFFFFu), static_cast<int>(key.second >> 32)};
  });
}

std::vector<Cell> sampleFrontier(std::vector<Cell>& frontier, Cell agent,
                                 const SamplingParams& params, Rng& rng) {
  std::vector<Cell> chosen;
  sampleFrontier(frontier, agent, params, rng, chosen);
  return chosen;
}

}  // namespace scout
