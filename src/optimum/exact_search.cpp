#include "scout/optimum/exact_search.hpp"

#include <algorithm>
#include <bit>
#include <chrono>
#include <unordered_map>

#include "scout/core/error.hpp"

namespace scout::optimum {

void ExactParams::validate() const {
  requireInRange<std::int64_t>("max_states", max_states, 1, std::int64_t{1} << 32);
}

const char* toString(ExactStatus status) noexcept {
  switch (status) {
    case ExactStatus::Solved:
      return "solved";
    case ExactStatus::StateCap:
      return "state_cap";
    case ExactStatus::Infeasible:
      return "infeasible";
  }
  return "unknown";
}

ExactResult exactSearch(const CoverageProblem& p, const ExactParams& params) {
  params.validate();
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  ExactResult result;
  const auto finish = [&](ExactStatus status) {
    result.status = status;
    result.time_s = std::chrono::duration<double>(Clock::now() - t0).count();
    return result;
  };
  if (!p.feasible()) return finish(ExactStatus::Infeasible);

  const std::size_t words = (p.targetCount() + 63) / 64;
  const int slots = p.headingDependent() ? kHeadings : 1;
  const auto slotOf = [&](int s) { return p.headingDependent() ? s : 0; };
  // Each scan as a bit set over the targets, per vertex and heading slot.
  std::vector<std::uint64_t> scan_bits(p.vertexCount() * static_cast<std::size_t>(slots) * words,
                                       0);
  const auto scanOf = [&](std::size_t v, int s) {
    return scan_bits.data() +
           (v * static_cast<std::size_t>(slots) + static_cast<std::size_t>(s)) * words;
  };
  for (std::size_t v = 0; v < p.vertexCount(); ++v) {
    for (int s = 0; s < slots; ++s) {
      std::uint64_t* bits = scanOf(v, s);
      for (const std::uint32_t t : p.seen(v, s)) bits[t / 64] |= std::uint64_t{1} << (t % 64);
    }
  }
  std::vector<std::uint64_t> free_bits(words, 0);
  for (std::size_t t = 0; t < p.targetCount(); ++t) {
    if (p.targetFree(t)) free_bits[t / 64] |= std::uint64_t{1} << (t % 64);
  }

  // States: explored bits (flat), vertex, slot, parent, depth, alive.
  std::vector<std::uint64_t> bits;
  struct State {
    std::uint32_t vertex;
    std::uint32_t parent;
    std::int32_t depth;
    std::uint8_t slot;
    std::uint8_t alive;
  };
  std::vector<State> states;
  // The kept states at each (vertex, slot).
  std::vector<std::vector<std::uint32_t>> kept(p.vertexCount() * static_cast<std::size_t>(slots));
  const auto bitsOf = [&](std::size_t i) { return bits.data() + i * words; };
  const auto done = [&](const std::uint64_t* b) {
    std::size_t covered = 0;
    std::size_t covered_free = 0;
    for (std::size_t w = 0; w < words; ++w) {
      covered += static_cast<std::size_t>(std::popcount(b[w]));
      covered_free += static_cast<std::size_t>(std::popcount(b[w] & free_bits[w]));
    }
    return p.done(covered, covered_free);
  };
  const auto subset = [&](const std::uint64_t* a, const std::uint64_t* b) {
    for (std::size_t w = 0; w < words; ++w) {
      if ((a[w] & ~b[w]) != 0) return false;
    }
    return true;
  };
  const auto walkTo = [&](std::size_t i) {
    std::vector<Cell> walk;
    for (std::size_t at = i;; at = states[at].parent) {
      walk.push_back(p.vertexCell(states[at].vertex));
      if (at == 0) break;
    }
    std::reverse(walk.begin(), walk.end());
    return walk;
  };

  const int start_slot = slotOf(kInitialHeadingSlot);
  bits.assign(scanOf(p.startVertex(), start_slot), scanOf(p.startVertex(), start_slot) + words);
  states.push_back({p.startVertex(), 0, 0, static_cast<std::uint8_t>(start_slot), 1});
  kept[p.startVertex() * static_cast<std::size_t>(slots) + static_cast<std::size_t>(start_slot)]
      .push_back(0);
  if (done(bitsOf(0))) {
    result.steps = 0;
    result.walk = walkTo(0);
    result.states = 1;
    return finish(ExactStatus::Solved);
  }
  std::vector<std::uint64_t> next(words);
  std::size_t layer_begin = 0;
  for (std::int32_t depth = 1;; ++depth) {
    const std::size_t layer_end = states.size();
    if (layer_begin == layer_end) return finish(ExactStatus::Infeasible);
    for (std::size_t i = layer_begin; i < layer_end; ++i) {
      if (states[i].alive == 0) continue;
      for (const CoverageProblem::Move m : p.moves(states[i].vertex)) {
        const int s = slotOf(m.slot);
        const std::uint64_t* here = bitsOf(i);
        const std::uint64_t* scan = scanOf(m.to, s);
        for (std::size_t w = 0; w < words; ++w) next[w] = here[w] | scan[w];
        std::vector<std::uint32_t>& at =
            kept[m.to * static_cast<std::size_t>(slots) + static_cast<std::size_t>(s)];
        bool dominated = false;
        for (const std::uint32_t j : at) {
          if (states[j].alive != 0 && subset(next.data(), bitsOf(j))) {
            dominated = true;
            break;
          }
        }
        if (dominated) continue;
        // Drop the states of this layer that the new one dominates.
        std::erase_if(at, [&](std::uint32_t j) {
          if (states[j].depth == depth && subset(bitsOf(j), next.data())) {
            states[j].alive = 0;
            return true;
          }
          return false;
        });
        const auto id = static_cast<std::uint32_t>(states.size());
        states.push_back(
            {m.to, static_cast<std::uint32_t>(i), depth, static_cast<std::uint8_t>(s), 1});
        bits.insert(bits.end(), next.begin(), next.end());
        at.push_back(id);
        if (done(next.data())) {
          result.steps = depth;
          result.walk = walkTo(id);
          result.states = states.size();
          return finish(ExactStatus::Solved);
        }
        if (static_cast<std::int64_t>(states.size()) >= params.max_states) {
          result.states = states.size();
          return finish(ExactStatus::StateCap);
        }
      }
    }
    layer_begin = layer_end;
  }
}

}  // namespace scout::optimum
