#pragma once
/// The belief's passability grid (unknown as free), kept up to date from the
/// belief's explored log instead of rebuilt at every decision: only explored
/// cells change state, so each decision costs what it explored. Another
/// belief (or one whose log went backwards) is rebuilt from scratch.

#include <cstddef>
#include <cstdint>

#include "scout/search/passability.hpp"
#include "scout/world/belief.hpp"

namespace scout {

class BeliefPassability {
 public:
  /// Brings the grid up to date with `belief` and returns it; it is
  /// search::makePassability(belief.map(), UnknownPolicy::Free) cell for cell.
  const search::PassabilityGrid& update(const Belief& belief);
  [[nodiscard]] const search::PassabilityGrid& grid() const noexcept { return passable_; }

 private:
  search::PassabilityGrid passable_;
  std::uint64_t identity_ = 0;
  std::size_t log_position_ = 0;
};

}  // namespace scout
