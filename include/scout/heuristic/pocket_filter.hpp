#pragma once
/// H4: fires next to small unexplored pockets, so the agent does not leave
/// islands of unexplored cells behind.
///
/// The paper's text allows several readings of H4; each is an option here, with
/// the sentence of the paper it follows. The defaults are the reading this
/// project always had (current mask, any filter, all filters, explored cells,
/// ">="), so results made before the options existed stay valid.

#include <array>
#include <cstdint>
#include <string>

#include "scout/grid/grid.hpp"

namespace scout {

/// How the filters' verdicts become H4.
enum class PocketFilterCombine : std::uint8_t {
  /// "On activation the value of H4 is set to 1": 1 if any filter fires (default).
  Any,
  /// "a set of filters that get activated": 1 only when every filter in use fires.
  All,
  /// "comprises of a set of filters": H4 = the number of filters that fire.
  Count,
  /// the same count divided by the number of filters in use (3 with all filters), in [0, 1].
  Fraction,
};

/// Which filters are in use.
enum class PocketFilterSet : std::uint8_t {
  /// "The filters are shown in Fig.": F1, F2 and F3 (default).
  All,
  /// "as the filter gets larger the acceptable number of unexplored cells
  /// increases": only filters larger than the sensor footprint (side 2r + 1),
  /// the ones a single scan cannot fill.
  LargerThanFootprint,
};

/// What a window cell contributes to a filter's sum.
enum class PocketFilterCounts : std::uint8_t {
  /// "return the number of explored gird cells in that region": 1 per explored
  /// cell; out of the grid counts as explored (default).
  Explored,
  /// "applyFilter(map, m, fp)" (Algorithm 1 passes the map): 1 per explored cell
  /// not known to be occupied; known obstacles and out of the grid (read as
  /// explored and occupied, as in the H3 state) count 0.
  ExploredFree,
};

/// When a filter fires.
enum class PocketFilterCompare : std::uint8_t {
  /// sum >= xi (default): 24 is the most the 5 x 5 filter can return, so this is
  /// the only reading under which F1 can fire.
  AtLeast,
  /// "higher than xi": the paper's literal words (F1 then never fires).
  Above,
};

/// Filter i sums the s_i x s_i window centred at the point, centre excluded,
/// and fires when the sum reaches xi_i (see the enums above for the readings).
struct PocketFilterParams {
  std::array<int, 3> sizes{5, 7, 9};
  std::array<int, 3> thresholds{24, 47, 78};
  PocketFilterCombine combine = PocketFilterCombine::Any;
  PocketFilterSet set = PocketFilterSet::All;
  PocketFilterCounts counts = PocketFilterCounts::Explored;
  PocketFilterCompare compare = PocketFilterCompare::AtLeast;
  /// Throws ParameterError for an even or out-of-range size, a threshold
  /// outside [0, s*s - 1] or an enum value out of range.
  void validate() const;
};

/// Which mask the filters read.
enum class PocketFilterMask : std::uint8_t {
  /// the current mask (default: the pocket is visible before travelling)
  Current,
  /// "applied on temp_mask", as the paper's text says (F1 and F2 always fill
  /// when r = 3: a constant unless combined with other readings)
  Temp,
  /// temp_mask without the scan at the frontier point itself: the cells only
  /// the point would see stay unexplored
  TempWithoutPoint,
};

/// Names used by configs, the CLI and job parameters: "any" / "all" / "count" /
/// "fraction", "all" / "larger", "explored" / "free", "ge" / "gt", "current" /
/// "temp" / "temp-without-point".
const char* toString(PocketFilterCombine v) noexcept;
const char* toString(PocketFilterSet v) noexcept;
const char* toString(PocketFilterCounts v) noexcept;
const char* toString(PocketFilterCompare v) noexcept;
const char* toString(PocketFilterMask v) noexcept;
/// Parse the names above; throw ParameterError naming `parameter` and the
/// allowed values.
PocketFilterCombine parsePocketFilterCombine(const std::string& text,
                                             const std::string& parameter = "filter_combine");
PocketFilterSet parsePocketFilterSet(const std::string& text,
                                     const std::string& parameter = "filter_set");
PocketFilterCounts parsePocketFilterCounts(const std::string& text,
                                           const std::string& parameter = "filter_counts");
PocketFilterCompare parsePocketFilterCompare(const std::string& text,
                                             const std::string& parameter = "filter_compare");
PocketFilterMask parsePocketFilterMask(const std::string& text,
                                       const std::string& parameter = "filter_mask");

/// One reading of H4: the mask and the filter options.
struct PocketFilterReading {
  PocketFilterMask mask = PocketFilterMask::Current;
  PocketFilterCombine combine = PocketFilterCombine::Any;
  PocketFilterSet set = PocketFilterSet::All;
  PocketFilterCounts counts = PocketFilterCounts::Explored;
  PocketFilterCompare compare = PocketFilterCompare::AtLeast;
  bool operator==(const PocketFilterReading&) const = default;
};
/// "MASK.COMBINE.SET.COUNTS.COMPARE", e.g. "current.any.all.explored.ge" (the default).
std::string readingName(const PocketFilterReading& reading);
/// Parses readingName()'s output; throws ParameterError naming `parameter`.
PocketFilterReading parseReading(const std::string& text,
                                 const std::string& parameter = "filter_reading");

/// Which of the three filters are in use for a sensor footprint of side
/// `footprint_side` [cells]. Throws ParameterError when none is (set "larger"
/// with a footprint at least as large as every filter).
std::array<bool, 3> activeFilters(const PocketFilterParams& params, int footprint_side);

/// H4 at `point`: `counts(cell) -> bool` says whether an in-grid window cell
/// counts (explored, or explored and free, in the chosen mask); `outside` is
/// what a cell outside the grid counts (true for Explored, false for
/// ExploredFree). Returns 0 or 1, or the count / fraction of firing filters.
template <typename Counts>
double pocketFilter(const PocketFilterParams& params, const std::array<bool, 3>& active, int width,
                    int height, Cell point, const Counts& counts, bool outside) {
  int used = 0;
  int fired = 0;
  for (std::size_t f = 0; f < params.sizes.size(); ++f) {
    if (!active[f]) continue;
    ++used;
    const int half = params.sizes[f] / 2;
    // The filter fires when at most `allowed` window cells do not count, so
    // counting stops at the first one too many (near a frontier, very soon).
    const int allowed = params.sizes[f] * params.sizes[f] - 1 - params.thresholds[f] -
                        (params.compare == PocketFilterCompare::Above ? 1 : 0);
    int missing = 0;
    for (int dy = -half; dy <= half && missing <= allowed; ++dy) {
      for (int dx = -half; dx <= half; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const Cell c{point.x + dx, point.y + dy};
        const bool inside = c.x >= 0 && c.y >= 0 && c.x < width && c.y < height;
        if (!(inside ? counts(c) : outside) && ++missing > allowed) break;
      }
    }
    const bool fires = missing <= allowed;
    fired += fires;
    if (fires && params.combine == PocketFilterCombine::Any) return 1;
    if (!fires && params.combine == PocketFilterCombine::All) return 0;
  }
  switch (params.combine) {
    case PocketFilterCombine::Any:
      return 0;
    case PocketFilterCombine::All:
      return 1;
    case PocketFilterCombine::Count:
      return fired;
    case PocketFilterCombine::Fraction:
      return static_cast<double>(fired) / used;
  }
  return 0;
}

/// The default reading on `explored(cell) -> bool` with all three filters: 1 if
/// any filter fires, else 0.
template <typename Explored>
int pocketFilter(const PocketFilterParams& params, int width, int height, Cell point,
                 const Explored& explored) {
  return static_cast<int>(
      pocketFilter(params, {true, true, true}, width, height, point, explored, true));
}

}  // namespace scout
