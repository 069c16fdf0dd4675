#pragma once
// A test double for H3: the number of unexplored cells of temp_mask in the
// (2r+1) x (2r+1) window around the candidate. Deterministic and cheap, and it
// reads temp_mask the way a learned model does (mask plus newly_explored).

#include <algorithm>

#include "scout/heuristic/future_return.hpp"

namespace scout::testing {

class WindowModel final : public FutureReturnModel {
 public:
  explicit WindowModel(int radius = 3) : radius_(radius) {}
  [[nodiscard]] std::string name() const override { return "window-test-double"; }
  void predict(const Belief& belief, std::span<const Candidate> candidates,
               std::span<double> h3) override {
    ++calls;
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      const Candidate& c = candidates[i];
      int unexplored = 0;
      for (int dy = -radius_; dy <= radius_; ++dy)
        for (int dx = -radius_; dx <= radius_; ++dx) {
          const Cell v{c.point.x + dx, c.point.y + dy};
          if (!belief.mask().contains(v) || belief.explored(v)) continue;
          const auto j = static_cast<std::uint32_t>(belief.mask().index(v));
          unexplored += !std::binary_search(c.newly_explored.begin(), c.newly_explored.end(), j);
        }
      h3[i] = unexplored;
    }
  }
  int calls = 0;

 private:
  int radius_;
};

}  // namespace scout::testing
