#include "scout/viewer/replay_document.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>

#include "scout/core/error.hpp"
#include "scout/episode/replay.hpp"
#include "scout/grid/random_rectangles.hpp"
#include "scout/grid/start_cell.hpp"
#include "scout/planner/planner_registry.hpp"
#include "scout/viewer/viewer_bundle.hpp"
#include "scout/world/coverage.hpp"
#include "support/temp_dir.hpp"

namespace scout::viewer {
namespace {

// What `scout run`'s trace keeps, and the decisions themselves to compare with.
class Recorder : public EpisodeObserver {
 public:
  void onDecision(const Decision& d, const Belief&, Cell agent, std::int64_t step) override {
    records.push_back(recordDecision(d, agent, step));
    originals.push_back(d);
  }
  void onStep(const Belief& belief, Cell, std::int64_t, std::size_t, std::size_t) override {
    explored.push_back(belief.exploredCount());
    log = belief.exploredLog();
  }
  std::vector<DecisionRecord> records;
  std::vector<Decision> originals;
  std::vector<std::size_t> explored;
  std::vector<std::uint32_t> log;
};

struct Episode {
  OccupancyGrid truth;
  EpisodeParams params;
  EpisodeRecord record;
  Recorder trace;
  Mask coverable;
};

std::unique_ptr<Episode> runOne(std::uint64_t seed, const std::string& planner = "cost-utility") {
  auto e = std::make_unique<Episode>();
  RandomRectanglesParams p;
  p.width = p.height = 30;
  e->truth = generateRandomRectangles(p, seed);
  const Cell start = drawStartCell(e->truth, seed).value();
  e->params.seed = seed;
  auto plan = makePlanner(defaultPlannerConfig(planner), e->params.sensor);
  e->record = runEpisode(e->truth, start, *plan, e->params, &e->trace);
  e->coverable = coverageTarget(e->truth, start, e->params.connectivity).coverable;
  return e;
}

ReplayEpisode replayOf(const Episode& e, const std::string& name = "cost-utility") {
  return ReplayEpisode{name,
                       ScoreMeaning::Heuristic,
                       e.record,
                       e.trace.records,
                       e.trace.log,
                       e.trace.explored,
                       nlohmann::ordered_json::object()};
}

TEST(ReplayEncodingTest, VarintsAndMovesRoundTrip) {
  const std::vector<std::uint64_t> values{0, 1, 127, 128, 300, 16384, 4294967296ULL, 7};
  for (std::size_t n = 0; n <= values.size(); ++n) {
    const std::span<const std::uint64_t> part(values.data(), n);
    EXPECT_EQ(decodeVarints(encodeVarints(part)),
              std::vector<std::uint64_t>(part.begin(), part.end()))
        << n;
  }
  const std::vector<Cell> path{{3, 2}, {4, 3}, {4, 4}, {10, 4}, {9, 4}};
  const std::string moves = encodeMoves(Cell{2, 2}, path);
  EXPECT_EQ(moves, "587a10,4;3");
  EXPECT_EQ(decodeMoves(Cell{2, 2}, moves), path);
  EXPECT_THROW(decodeVarints("@@@@"), Error);
  EXPECT_THROW(decodeVarints(encodeVarints(std::vector<std::uint64_t>{300}).substr(0, 2)), Error);
  EXPECT_THROW(decodeMoves(Cell{0, 0}, "4"), Error);
  EXPECT_THROW(decodeMoves(Cell{0, 0}, "a1,2"), Error);
}

// The per-step deltas give back the belief that EpisodeReplay rebuilds from
// the trajectory, at every step, and the explored cells of C equal the record's curve.
TEST(ReplayDataTest, DeltasReconstructTheBelief) {
  const auto e = runOne(3);
  ASSERT_TRUE(e->record.success()) << e->record.failure;
  const std::array<ReplayEpisode, 1> episodes{replayOf(*e)};
  const nlohmann::ordered_json data = replayData(e->truth, e->coverable, episodes);
  EXPECT_EQ(data["format"], "scout-replay");
  const nlohmann::ordered_json& ep = data["episodes"][0];
  const auto counts = decodeVarints(ep["explored_counts"].get<std::string>());
  const auto gaps = decodeVarints(ep["explored_cells"].get<std::string>());
  ASSERT_EQ(counts.size(), e->record.trajectory.size());
  const std::vector<Cell> trajectory =
      decodeMoves(e->record.trajectory.front(), ep["moves"].get<std::string>());
  ASSERT_EQ(trajectory.size() + 1, e->record.trajectory.size());
  EXPECT_TRUE(std::equal(trajectory.begin(), trajectory.end(), e->record.trajectory.begin() + 1));

  // The truth and C as the page decodes them: runs of (value, length).
  const auto truth_runs = decodeVarints(data["truth"].get<std::string>());
  std::vector<std::uint8_t> truth;
  for (std::size_t k = 0; k + 1 < truth_runs.size(); k += 2) {
    truth.insert(truth.end(), truth_runs[k + 1], static_cast<std::uint8_t>(truth_runs[k]));
  }
  ASSERT_EQ(truth.size(), e->truth.size());
  for (std::size_t i = 0; i < truth.size(); ++i) {
    ASSERT_EQ(truth[i], static_cast<std::uint8_t>(e->truth[i])) << i;
  }

  EpisodeReplay replay(e->truth, e->record.trajectory, e->params.sensor);
  std::vector<std::uint8_t> mask(e->truth.size(), 0);
  std::size_t at = 0;
  std::size_t in_c = 0;
  for (std::size_t s = 0; s < counts.size(); ++s) {
    std::uint64_t cell = 0;
    for (std::uint64_t k = 0; k < counts[s]; ++k, ++at) {
      cell = k == 0 ? gaps[at] : cell + gaps[at];
      ASSERT_LT(cell, mask.size());
      ASSERT_EQ(mask[cell], 0) << "cell " << cell << " explored twice";
      mask[cell] = 1;
      in_c += e->coverable[cell];
    }
    replay.advanceTo(static_cast<std::int64_t>(s));
    for (std::size_t i = 0; i < mask.size(); ++i) {
      ASSERT_EQ(mask[i], replay.belief().mask()[i]) << "step " << s << " cell " << i;
    }
    ASSERT_EQ(in_c, e->record.covered[s]) << "step " << s;
  }
  EXPECT_EQ(at, gaps.size());
}

TEST(ReplayDataTest, CandidatesEqualTheDecisions) {
  const auto e = runOne(5, "paper");
  const std::array<ReplayEpisode, 1> episodes{replayOf(*e, "paper")};
  const nlohmann::ordered_json data = replayData(e->truth, e->coverable, episodes);
  const nlohmann::ordered_json& decisions = data["episodes"][0]["decisions"];
  ASSERT_EQ(decisions.size(), e->trace.originals.size());
  ASSERT_EQ(static_cast<std::int64_t>(decisions.size()), e->record.decisions);
  std::vector<std::uint64_t> frontier;
  // Candidate terms are written at 9 significant digits.
  const auto same = [](const nlohmann::ordered_json& stored, double value) {
    return std::fabs(stored.get<double>() - value) <= 1e-8 * std::max(1.0, std::fabs(value));
  };
  for (std::size_t k = 0; k < decisions.size(); ++k) {
    const Decision& d = e->trace.originals[k];
    const nlohmann::ordered_json& j = decisions[k];
    const Cell agent{j["agent"][0].get<int>(), j["agent"][1].get<int>()};
    EXPECT_EQ(j["chosen"].get<int>(), d.chosen);
    EXPECT_EQ(j["sampled"].size(), 2 * d.sampled.size());
    ASSERT_EQ(j["candidates"].size(), d.candidates.size());
    for (std::size_t i = 0; i < d.candidates.size(); ++i) {
      const Candidate& c = d.candidates[i];
      const nlohmann::ordered_json& row = j["candidates"][i];
      EXPECT_EQ(row[0].get<int>(), c.point.x);
      EXPECT_EQ(row[1].get<int>(), c.point.y);
      EXPECT_TRUE(same(row[2], c.h1)) << row[2] << " vs " << c.h1;
      EXPECT_TRUE(same(row[3], c.h2)) << row[3] << " vs " << c.h2;
      EXPECT_TRUE(same(row[4], c.h3)) << row[4] << " vs " << c.h3;
      EXPECT_TRUE(same(row[5], c.h4)) << row[5] << " vs " << c.h4;
      EXPECT_TRUE(same(row[6], c.score)) << row[6] << " vs " << c.score;
      EXPECT_EQ(decodeMoves(agent, row[7].get<std::string>()), c.path) << k << " " << i;
    }
    // The frontier: the previous decision's, with the cells added and removed
    // (sorted row-major indices, the first absolute and then the gaps).
    const auto cells = [](const nlohmann::ordered_json& text) {
      std::vector<std::uint64_t> v = decodeVarints(text.get<std::string>());
      for (std::size_t i = 1; i < v.size(); ++i) v[i] += v[i - 1];
      return v;
    };
    std::vector<std::uint64_t> next;
    const std::vector<std::uint64_t> added = cells(j["frontier_added"]);
    std::set_union(frontier.begin(), frontier.end(), added.begin(), added.end(),
                   std::back_inserter(next));
    const std::vector<std::uint64_t> removed = cells(j["frontier_removed"]);
    frontier.clear();
    std::set_difference(next.begin(), next.end(), removed.begin(), removed.end(),
                        std::back_inserter(frontier));
    std::vector<std::uint64_t> expected;
    for (const Cell c : d.frontier) {
      expected.push_back(static_cast<std::uint64_t>(c.y * e->truth.width() + c.x));
    }
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(frontier, expected) << "decision " << k;
  }
}

TEST(ReplayDocumentTest, SameSeedSameBytesAndReadBack) {
  testing::TempDir dir("replay");
  for (const char* name : {"a.html", "b.html"}) {
    const auto e = runOne(7);
    const std::array<ReplayEpisode, 1> episodes{replayOf(*e)};
    writeReplayHtml(dir.path() / name, e->truth, e->coverable, episodes);
  }
  const auto read = [](const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string a = read(dir.path() / "a.html");
  EXPECT_EQ(a, read(dir.path() / "b.html"));
  EXPECT_NE(a.find(std::string(viewerBundle()).substr(0, 40)), std::string::npos);
  const nlohmann::ordered_json data = readReplayData(dir.path() / "a.html");
  EXPECT_EQ(data["episodes"][0]["name"], "cost-utility");
}

TEST(ReplayDocumentTest, NamesAreSafeInsideTheScriptElement) {
  const auto e = runOne(2);
  ReplayEpisode episode = replayOf(*e, "</script><b>x");
  const std::string html =
      replayHtml(replayData(e->truth, e->coverable, std::span(&episode, 1)), episode.name);
  EXPECT_EQ(html.find("</script><b>"), std::string::npos);
  EXPECT_NE(html.find("<\\/script><b>x"), std::string::npos);
}

TEST(ReplayDocumentTest, BadInputIsAClearError) {
  const auto e = runOne(2);
  const ReplayEpisode episode = replayOf(*e);
  EXPECT_THROW(replayData(e->truth, Mask(3, 3), std::span(&episode, 1)), Error);
  EXPECT_THROW(replayData(e->truth, e->coverable, {}), Error);
  std::vector<std::size_t> short_counts(e->trace.explored.begin(), e->trace.explored.end() - 1);
  ReplayEpisode cut = replayOf(*e);
  const ReplayEpisode bad{cut.name,         cut.meaning,  cut.record, cut.decisions,
                          cut.explored_log, short_counts, {}};
  try {
    (void)replayData(e->truth, e->coverable, std::span(&bad, 1));
    FAIL() << "no error";
  } catch (const Error& err) {
    EXPECT_NE(std::string(err.what()).find("explored counts"), std::string::npos) << err.what();
  }
  testing::TempDir dir("replay-bad");
  {
    std::ofstream out(dir.path() / "not.html");
    out << "<html>nothing</html>";
  }
  try {
    (void)readReplayData(dir.path() / "not.html");
    FAIL() << "no error";
  } catch (const Error& err) {
    EXPECT_NE(std::string(err.what()).find("not.html"), std::string::npos) << err.what();
  }
  EXPECT_THROW(readReplayData(dir.path() / "missing.html"), Error);
}

}  // namespace
}  // namespace scout::viewer
