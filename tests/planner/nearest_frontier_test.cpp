// The nearest-frontier planner (nearest_frontier.hpp): its choice on a
// hand-drawn belief, and the fast path (tracked frontier, incremental
// passability, search to the nearest layer) against the reference path on
// every decision of whole episodes: random maps, 4- and 8-connected, the
// square sensor and the laser, and a downsampled DungeonMap.
#include "scout/planner/nearest_frontier.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "scout/episode/episode.hpp"
#include "scout/grid/map_generator.hpp"
#include "scout/grid/start_cell.hpp"
#include "scout/io/map_file.hpp"
#include "support/ascii_belief.hpp"

namespace scout {
namespace {

using testing::asciiBelief;
using testing::findMark;

std::vector<Cell> rowMajor(std::vector<Cell> cells) {
  std::sort(cells.begin(), cells.end(),
            [](Cell p, Cell q) { return p.y != q.y ? p.y < q.y : p.x < q.x; });
  return cells;
}

// Decides with the reference path (the episode follows it) and the fast path,
// and counts the decisions where the two differ, describing the first.
class ComparingPlanner final : public Planner {
 public:
  explicit ComparingPlanner(Connectivity connectivity)
      : fast_(connectivity), reference_(connectivity, /*reference=*/true) {}
  [[nodiscard]] std::string name() const override { return "nearest"; }
  using Planner::decide;
  void decide(const PlanningContext& context, Decision& out) override {
    reference_.decide(context, out);
    fast_.decide(context, fast_decision_);  // one Decision throughout: buffers reused
    ++decisions_;
    if (out.chosen >= 0) ++chosen_;
    const std::string difference = differs(out, fast_decision_);
    if (!difference.empty() && mismatches_++ == 0) {
      std::ostringstream s;
      s << "decision " << decisions_ << " at " << context.agent << ": " << difference;
      first_mismatch_ = s.str();
    }
  }
  /// Starts counting mismatches afresh (one episode's).
  void resetMismatches() {
    mismatches_ = 0;
    first_mismatch_.clear();
  }
  [[nodiscard]] int decisions() const noexcept { return decisions_; }
  [[nodiscard]] int chosen() const noexcept { return chosen_; }
  [[nodiscard]] int mismatches() const noexcept { return mismatches_; }
  [[nodiscard]] const std::string& firstMismatch() const noexcept { return first_mismatch_; }

 private:
  static std::string differs(const Decision& reference, const Decision& fast) {
    if (rowMajor(reference.frontier) != rowMajor(fast.frontier)) return "frontier";
    if (reference.fallback != fast.fallback) return "fallback";
    if (reference.chosen != fast.chosen) return "chosen";
    if (reference.sampled != fast.sampled) return "sampled";
    if (reference.candidates.size() != fast.candidates.size()) return "candidate count";
    const Candidate* r = reference.best();
    const Candidate* f = fast.best();
    if (r == nullptr) return "";
    std::ostringstream s;
    if (!(r->point == f->point)) s << "point " << r->point << " vs " << f->point;
    if (r->h2 != f->h2) s << " h2 " << r->h2 << " vs " << f->h2;
    if (r->path != f->path) s << " path";
    if (r->score != f->score || r->reachable != f->reachable) s << " score";
    return s.str();
  }

  NearestFrontierPlanner fast_;
  NearestFrontierPlanner reference_;
  Decision fast_decision_;
  int decisions_ = 0;
  int chosen_ = 0;
  int mismatches_ = 0;
  std::string first_mismatch_;
};

EpisodeParams paramsFor(Connectivity connectivity, const SensorModel& sensor) {
  EpisodeParams params;
  params.sensor = sensor;
  params.connectivity = connectivity;
  return params;
}

SensorModel laser(double range, int beams) {
  LaserParams laser;
  laser.range = range;
  laser.beams = beams;
  return SensorModel(SensorShape::Laser, 3, false, laser);
}

// Every decision of one episode on `truth` from its seeded start cell.
void expectSameDecisions(ComparingPlanner& planner, const OccupancyGrid& truth,
                         const EpisodeParams& params, std::uint64_t seed, const std::string& what) {
  const std::optional<Cell> start = drawStartCell(truth, seed);
  ASSERT_TRUE(start.has_value()) << what;
  const int before = planner.decisions();
  planner.resetMismatches();
  const EpisodeRecord record = runEpisode(truth, *start, planner, params);
  EXPECT_GT(planner.decisions(), before) << what;
  EXPECT_GT(record.steps, 0) << what;
  EXPECT_EQ(planner.mismatches(), 0) << what << ": " << planner.firstMismatch();
}

Decision decideOn(const std::initializer_list<std::string>& rows, Connectivity connectivity,
                  bool reference) {
  const Belief belief = asciiBelief(rows);
  Rng rng(1);
  NearestFrontierPlanner planner(connectivity, reference);
  return planner.decide(PlanningContext{belief, findMark(rows, 'A'), rng});
}

TEST(NearestFrontierPlanner, ChoosesByPathLengthThenEuclideanDistanceThenRowMajor) {
  // Two unexplored holes; their explored 8-neighbours are frontier cells. From
  // A = (4, 5), 4-connected, (4, 3) and (5, 4) are both 2 steps away; (5, 4) is
  // nearer in Euclidean distance (2 against 4) though later in row-major order.
  const std::initializer_list<std::string> holes = {
      "#########",  //
      "#.......#",  //
      "#..?....#",  //
      "#.....?.#",  //
      "#.......#",  //
      "#...A...#",  //
      "#.......#",  //
      "#########",  //
  };
  // A corridor open at both ends: (1, 1) and (7, 1) are 3 steps and 9 in
  // squared distance from A; the earlier in row-major order wins.
  const std::initializer_list<std::string> corridor = {
      "?#######?",  //
      "?...A...?",  //
      "?#######?",  //
  };
  for (const bool reference : {false, true}) {
    const Decision four = decideOn(holes, Connectivity::Four, reference);
    ASSERT_NE(four.best(), nullptr);
    EXPECT_EQ(four.best()->point, (Cell{5, 4})) << reference;
    EXPECT_EQ(four.best()->h2, 2.0);
    EXPECT_EQ(four.best()->score, -2.0);
    EXPECT_EQ(four.best()->path.size(), 2u);
    EXPECT_EQ(four.best()->path.back(), (Cell{5, 4}));
    EXPECT_EQ(four.sampled, (std::vector<Cell>{Cell{5, 4}}));
    EXPECT_EQ(four.frontier.size(), 16u);  // two rings of 8
    EXPECT_FALSE(four.fallback);

    const Decision eight = decideOn(holes, Connectivity::Eight, reference);
    ASSERT_NE(eight.best(), nullptr);
    EXPECT_EQ(eight.best()->point, (Cell{5, 4}));
    EXPECT_DOUBLE_EQ(eight.best()->h2, 1.4142135623730951);
    EXPECT_EQ(eight.best()->path, (std::vector<Cell>{Cell{5, 4}}));

    const Decision ends = decideOn(corridor, Connectivity::Four, reference);
    ASSERT_NE(ends.best(), nullptr);
    EXPECT_EQ(ends.best()->point, (Cell{1, 1})) << reference;
    EXPECT_EQ(ends.best()->path, (std::vector<Cell>{{3, 1}, {2, 1}, {1, 1}}));
  }
}

TEST(NearestFrontierPlanner, FastPathDecidesAsTheReferenceOnRandomMapEpisodes) {
  const std::vector<SensorModel> sensors = {SensorModel{}, laser(20, 360)};
  for (const Connectivity connectivity : {Connectivity::Four, Connectivity::Eight}) {
    ComparingPlanner planner(connectivity);  // one planner across episodes and maps
    for (const int size : {30, 60, 100}) {
      for (std::uint64_t seed = 1; seed <= 2; ++seed) {
        RandomRectanglesParams rectangles;
        rectangles.width = rectangles.height = size;
        RoomsParams rooms;
        rooms.width = rooms.height = size;
        MazeParams maze;
        maze.width = maze.height = size;
        const std::vector<MapGeneratorParams> generators = {rectangles, rooms, maze};
        for (const MapGeneratorParams& generator : generators) {
          const OccupancyGrid truth = generateMap(generator, seed);
          for (std::size_t s = 0; s < sensors.size(); ++s) {
            // The laser on the larger maps only: it sees most of a small one at once.
            if (s == 1 && size < 60) continue;
            std::ostringstream what;
            what << mapGeneratorName(generator) << " " << size << " seed " << seed
                 << (s == 0 ? " square" : " laser") << " connectivity "
                 << static_cast<int>(connectivity);
            expectSameDecisions(planner, truth, paramsFor(connectivity, sensors[s]), seed,
                                what.str());
          }
        }
      }
    }
    // Real comparisons: many decisions, most with a choice.
    EXPECT_GT(planner.decisions(), 500);
    EXPECT_GT(planner.chosen(), 500);
  }
}

TEST(NearestFrontierPlanner, FastPathDecidesAsTheReferenceOnADungeonMap) {
  const std::filesystem::path file =
      std::filesystem::path(SCOUT_DATA_DIR) / "dungeon" / "train" / "103.png";
  io::MapReadOptions options;
  options.image_rule = io::ImageRule::Dungeon;
  options.downsample = 4;
  const OccupancyGrid truth = io::readTruthMap(file, options);
  ASSERT_GE(truth.width(), 100);
  for (const Connectivity connectivity : {Connectivity::Four, Connectivity::Eight}) {
    ComparingPlanner planner(connectivity);
    expectSameDecisions(planner, truth, paramsFor(connectivity, laser(20, 720)), 1, "laser");
    expectSameDecisions(planner, truth, paramsFor(connectivity, SensorModel{}), 2, "square");
    EXPECT_GT(planner.chosen(), 50);
  }
}

TEST(NearestFrontierPlanner, FastAndReferenceEpisodesWalkTheSameTrajectory) {
  RoomsParams rooms;
  rooms.width = rooms.height = 80;
  const OccupancyGrid truth = generateMap(rooms, 7);
  const Cell start = *drawStartCell(truth, 7);
  for (const Connectivity connectivity : {Connectivity::Four, Connectivity::Eight}) {
    const EpisodeParams params = paramsFor(connectivity, SensorModel{});
    NearestFrontierPlanner fast(connectivity);
    NearestFrontierPlanner reference(connectivity, true);
    const EpisodeRecord a = runEpisode(truth, start, fast, params);
    const EpisodeRecord b = runEpisode(truth, start, reference, params);
    EXPECT_TRUE(b.success());
    EXPECT_EQ(a.trajectory, b.trajectory);
    EXPECT_EQ(a.decisions, b.decisions);
    // The point of the fast path: it searches much less.
    EXPECT_LT(a.expansions, b.expansions);
  }
}

}  // namespace
}  // namespace scout
