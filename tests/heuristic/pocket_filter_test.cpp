#include "scout/heuristic/pocket_filter.hpp"

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>
#include <vector>

#include "scout/core/error.hpp"
#include "scout/heuristic/evaluator.hpp"
#include "scout/world/belief.hpp"

namespace scout {
namespace {

// A hand-drawn belief: '.' explored free, '#' explored occupied, '?' unexplored
// (free in truth), 'A' the agent and 'P' the frontier point (both explored
// free). Each explored cell is scanned on its own (a radius-0 footprint), so
// the mask is exactly the drawing.
struct AsciiBelief {
  Belief belief;
  Cell agent{-1, -1};
  Cell point{-1, -1};
};

AsciiBelief asciiBelief(std::initializer_list<std::string> rows) {
  const std::vector<std::string> lines(rows);
  const int h = static_cast<int>(lines.size());
  const int w = static_cast<int>(lines.front().size());
  OccupancyGrid truth(w, h, CellState::Free);
  AsciiBelief out{Belief(w, h)};
  const Footprint single(SensorModel{SensorShape::Square, 0, false});
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const char c = lines[static_cast<std::size_t>(y)].at(static_cast<std::size_t>(x));
      if (c == '#') truth(Cell{x, y}) = CellState::Occupied;
      if (c == 'A') out.agent = {x, y};
      if (c == 'P') out.point = {x, y};
    }
  }
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (lines[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)] != '?') {
        out.belief.scan(truth, Cell{x, y}, single);
      }
    }
  }
  return out;
}

// H4 at the drawing's point on the current mask, all three filters in use.
double currentH4(const AsciiBelief& b, const PocketFilterParams& params) {
  const Mask& mask = b.belief.mask();
  const Grid<CellState>& known = b.belief.map();
  const bool free_only = params.counts == PocketFilterCounts::ExploredFree;
  return pocketFilter(
      params, activeFilters(params, 7), mask.width(), mask.height(), b.point,
      [&](Cell v) { return mask(v) != 0 && (!free_only || known(v) != CellState::Occupied); },
      !free_only);
}

PocketFilterParams with(PocketFilterCombine combine, PocketFilterSet set = PocketFilterSet::All,
                        PocketFilterCounts counts = PocketFilterCounts::Explored,
                        PocketFilterCompare compare = PocketFilterCompare::AtLeast) {
  PocketFilterParams p;
  p.combine = combine;
  p.set = set;
  p.counts = counts;
  p.compare = compare;
  return p;
}

// 11 x 11 around P = (5, 5): every 5 x 5 / 7 x 7 / 9 x 9 window is inside.
const AsciiBelief kExplored = asciiBelief({
    "...........",
    "...........",
    "...........",
    "...........",
    "...........",
    ".....P.....",
    "...........",
    "...........",
    "...........",
    "...........",
    "...........",
});
// One unexplored cell at distance 2: F1 23 of 24 (quiet), F2 47 of 48, F3 79 of 80.
const AsciiBelief kHoleAt2 = asciiBelief({
    "...........",
    "...........",
    "...........",
    "...........",
    "...........",
    ".....P.?...",
    "...........",
    "...........",
    "...........",
    "...........",
    "...........",
});
// One unexplored cell at distance 3 and one at 4: F1 24, F2 47, F3 78.
const AsciiBelief kHolesAt3And4 = asciiBelief({
    "...........",
    "...........",
    "...........",
    "...........",
    "...........",
    ".....P..?..",
    "...........",
    "...........",
    "...........",
    ".........?.",
    "...........",
});
// Three unexplored cells at distance 4 only: F1 and F2 full, F3 77 of 80.
const AsciiBelief kRingAt4 = asciiBelief({
    "...........",
    ".?.?.?.....",
    "...........",
    "...........",
    "...........",
    ".....P.....",
    "...........",
    "...........",
    "...........",
    "...........",
    "...........",
});
// Fully explored, three known obstacles next to P: F1 21 free cells of 24,
// F2 45 of 48, F3 77 of 80.
const AsciiBelief kObstacles = asciiBelief({
    "...........",
    "...........",
    "...........",
    "...........",
    "....##.....",
    ".....P#....",
    "...........",
    "...........",
    "...........",
    "...........",
    "...........",
});
// A frontier: P faces a large unexplored region.
const AsciiBelief kFrontier = asciiBelief({
    "......?????",
    "......?????",
    "......?????",
    "......?????",
    "......?????",
    ".....P?????",
    "......?????",
    "......?????",
    "......?????",
    "......?????",
    "......?????",
});

TEST(PocketFilter, CombineAnyFiresNearAPocketNotAtAFrontier) {
  EXPECT_EQ(currentH4(kHoleAt2, with(PocketFilterCombine::Any)), 1);
  EXPECT_EQ(currentH4(kFrontier, with(PocketFilterCombine::Any)), 0);
}

TEST(PocketFilter, CombineAllNeedsEveryFilter) {
  EXPECT_EQ(currentH4(kExplored, with(PocketFilterCombine::All)), 1);
  EXPECT_EQ(currentH4(kHoleAt2, with(PocketFilterCombine::All)), 0);  // F1 quiet
}

TEST(PocketFilter, CombineCountAndFractionCountFiringFilters) {
  EXPECT_EQ(currentH4(kExplored, with(PocketFilterCombine::Count)), 3);
  EXPECT_EQ(currentH4(kHoleAt2, with(PocketFilterCombine::Count)), 2);
  EXPECT_EQ(currentH4(kFrontier, with(PocketFilterCombine::Count)), 0);
  EXPECT_DOUBLE_EQ(currentH4(kHoleAt2, with(PocketFilterCombine::Fraction)), 2.0 / 3.0);
  EXPECT_EQ(currentH4(kFrontier, with(PocketFilterCombine::Fraction)), 0);
}

TEST(PocketFilter, SetLargerUsesOnlyFiltersTheFootprintCannotFill) {
  const auto larger = with(PocketFilterCombine::Any, PocketFilterSet::LargerThanFootprint);
  EXPECT_EQ(activeFilters(larger, 7), (std::array<bool, 3>{false, false, true}));
  EXPECT_EQ(activeFilters(larger, 3), (std::array<bool, 3>{true, true, true}));
  EXPECT_THROW(activeFilters(larger, 9), ParameterError);
  // F1 and F2 fire on kRingAt4 but F3 does not: "all" fires, "larger" not.
  EXPECT_EQ(currentH4(kRingAt4, with(PocketFilterCombine::Any)), 1);
  EXPECT_EQ(currentH4(kRingAt4, larger), 0);
  EXPECT_EQ(currentH4(kHolesAt3And4, larger), 1);  // F3: 78 >= 78
}

TEST(PocketFilter, CountsFreeTreatsKnownObstaclesAndTheOutsideAsZero) {
  const auto free =
      with(PocketFilterCombine::Any, PocketFilterSet::All, PocketFilterCounts::ExploredFree);
  EXPECT_EQ(currentH4(kObstacles, with(PocketFilterCombine::Any)), 1);
  EXPECT_EQ(currentH4(kObstacles, free), 0);
  EXPECT_EQ(currentH4(kExplored, free), 1);
  // In a corner the outside counts as explored, not as free.
  AsciiBelief corner = kExplored;
  corner.point = {0, 0};
  EXPECT_EQ(currentH4(corner, with(PocketFilterCombine::Any)), 1);
  EXPECT_EQ(currentH4(corner, free), 0);
}

TEST(PocketFilter, CompareAboveIsThePapersHigherThan) {
  const auto gt = with(PocketFilterCombine::Any, PocketFilterSet::All, PocketFilterCounts::Explored,
                       PocketFilterCompare::Above);
  // F2 47 and F3 78 reach their thresholds but do not exceed them; F1 can never.
  EXPECT_EQ(currentH4(kHolesAt3And4, with(PocketFilterCombine::Any)), 1);
  EXPECT_EQ(currentH4(kHolesAt3And4, gt), 0);
  EXPECT_EQ(currentH4(kExplored, gt), 1);  // F2: 48 > 47
  auto gt_count = gt;
  gt_count.combine = PocketFilterCombine::Count;
  EXPECT_EQ(currentH4(kExplored, gt_count), 2);  // F1 never fires
}

// The masks need a path: the agent at A walks to P (two steps east) with the
// paper's sensor (r = 3). The mask is explored except the '?' cells; which of
// them the walk sees decides what each mask reads. F3 only ("larger"), so one
// window of 9 x 9 around P = (5, 5) with at most 2 cells missing.
struct MaskCase {
  double current;
  double temp;
  double without_point;
};

MaskCase maskH4(const AsciiBelief& b) {
  const Footprint fp(SensorModel{SensorShape::Square, 3, false});
  MaskCase out{};
  for (const auto mask :
       {PocketFilterMask::Current, PocketFilterMask::Temp, PocketFilterMask::TempWithoutPoint}) {
    EvaluatorParams params;
    params.weights = {1, 12, 0, 20};
    params.filter_mask = mask;
    params.filters.set = PocketFilterSet::LargerThanFootprint;
    CandidateEvaluator fast(params, fp);
    std::vector<Candidate> a;
    std::vector<Candidate> r;
    const std::vector<Cell> points{b.point};
    fast.evaluate(b.belief, b.agent, points, a);
    evaluateReference(params, fp, nullptr, b.belief, b.agent, points, r);
    EXPECT_EQ(a.size(), 1u);
    EXPECT_EQ(r.size(), 1u);
    if (a.size() != 1 || r.size() != 1) return out;
    EXPECT_EQ(a[0].path, (std::vector<Cell>{{4, 5}, {5, 5}}));
    EXPECT_EQ(a[0].h4, r[0].h4) << "fast and reference differ for mask " << toString(mask);
    (mask == PocketFilterMask::Current ? out.current
     : mask == PocketFilterMask::Temp  ? out.temp
                                       : out.without_point) = a[0].h4;
  }
  return out;
}

TEST(PocketFilter, MasksTempAndTempWithoutPoint) {
  // Three cells at x = 8: only P itself (x 2..8) sees them; the cell at x = 4
  // (x 1..7) does not. temp fires, the other two do not.
  const MaskCase seen_from_point = maskH4(asciiBelief({
      "...........",
      "...........",
      "...........",
      "........?..",
      "........?..",
      "...AxP..?..",
      "...........",
      "...........",
      "...........",
      "...........",
      "...........",
  }));
  EXPECT_EQ(seen_from_point.current, 0);
  EXPECT_EQ(seen_from_point.temp, 1);
  EXPECT_EQ(seen_from_point.without_point, 0);
  // Three cells at x = 7: the path's first step sees them, so both temp
  // readings fire; the current mask still misses them.
  const MaskCase seen_on_the_way = maskH4(asciiBelief({
      "...........",
      "...........",
      "...........",
      ".......?...",
      ".......?...",
      "...AxP.?...",
      "...........",
      "...........",
      "...........",
      "...........",
      "...........",
  }));
  EXPECT_EQ(seen_on_the_way.current, 0);
  EXPECT_EQ(seen_on_the_way.temp, 1);
  EXPECT_EQ(seen_on_the_way.without_point, 1);
  // Three cells at x = 9 are outside every scan: no mask fires.
  const MaskCase unseen = maskH4(asciiBelief({
      "...........",
      "...........",
      "...........",
      ".........?.",
      ".........?.",
      "...AxP...?.",
      "...........",
      "...........",
      "...........",
      "...........",
      "...........",
  }));
  EXPECT_EQ(unseen.current, 0);
  EXPECT_EQ(unseen.temp, 0);
  EXPECT_EQ(unseen.without_point, 0);
  // Nothing unexplored: every mask fires.
  const MaskCase all_explored = maskH4(asciiBelief({
      "...........",
      "...........",
      "...........",
      "...........",
      "...........",
      "...AxP.....",
      "...........",
      "...........",
      "...........",
      "...........",
      "...........",
  }));
  EXPECT_EQ(all_explored.current, 1);
  EXPECT_EQ(all_explored.without_point, 1);
}

TEST(PocketFilter, ReadingNamesRoundTripAndErrorsNameTheParameter) {
  const PocketFilterReading r{PocketFilterMask::TempWithoutPoint, PocketFilterCombine::Fraction,
                              PocketFilterSet::LargerThanFootprint,
                              PocketFilterCounts::ExploredFree, PocketFilterCompare::Above};
  EXPECT_EQ(readingName(r), "temp-without-point.fraction.larger.free.gt");
  EXPECT_EQ(parseReading(readingName(r)), r);
  EXPECT_EQ(readingName(PocketFilterReading{}), "current.any.all.explored.ge");
  try {
    parsePocketFilterCombine("some");
    FAIL() << "no error";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.name(), "filter_combine");
    EXPECT_NE(std::string(e.what()).find("any, all, count, fraction"), std::string::npos);
  }
  EXPECT_THROW(parseReading("current.any.all.explored"), ParameterError);
  PocketFilterParams bad;
  bad.compare = static_cast<PocketFilterCompare>(7);
  try {
    bad.validate();
    FAIL() << "no error";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.name(), "filter_compare");
  }
}

}  // namespace
}  // namespace scout
