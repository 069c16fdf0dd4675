#include "scout/viewer/replay_document.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

#include "scout/core/error.hpp"
#include "scout/episode/replay.hpp"
#include "scout/grid/random_rectangles.hpp"
#include "scout/grid/start_cell.hpp"
#include "scout/planner/planner_registry.hpp"
#include "scout/rollout/planner_factory.hpp"
#include "scout/viewer/viewer_bundle.hpp"
#include "scout/world/coverage.hpp"
#include "support/temp_dir.hpp"

namespace scout::viewer {
namespace {

// What `scout run`'s trace keeps, and the decisions themselves to compare with.
class Recorder : public EpisodeObserver {
 public:
  void onDecision(const Decision& d, const Belief& belief, Cell agent, std::int64_t step) override {
    records.push_back(recorder.record(d, agent, step, belief.width()));
    originals.push_back(d);
  }
  void onStep(const Belief& belief, Cell, std::int64_t, std::size_t, std::size_t) override {
    explored.push_back(belief.exploredCount());
    log = belief.exploredLog();
  }
  DecisionRecorder recorder;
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

// The decision columns read back as the page reads them.
struct Columns {
  explicit Columns(const nlohmann::ordered_json& d) {
    count = d["count"].get<std::size_t>();
    for (const char* key : {"step", "agent", "chosen", "flags", "sampled_counts", "sampled",
                            "frontier_added_counts", "frontier_added", "frontier_removed_counts",
                            "frontier_removed", "candidate_counts", "point"}) {
      ints[key] = decodeVarints(d[key].get<std::string>());
    }
    for (const char* key : {"h1", "h2", "h3", "h4", "score"}) {
      std::istringstream text(d[key].get<std::string>());
      std::string value;
      while (std::getline(text, value, ',')) numbers[key].push_back(std::stod(value));
    }
    std::istringstream in(d["paths"].get<std::string>());
    std::string path;
    while (std::getline(in, path, ' ')) paths.push_back(path);
    if (ints["point"].empty()) paths.clear();
  }
  std::size_t count = 0;
  std::map<std::string, std::vector<std::uint64_t>> ints;
  std::map<std::string, std::vector<double>> numbers;
  std::vector<std::string> paths;
};

TEST(ReplayDataTest, CandidatesEqualTheDecisions) {
  const auto e = runOne(5, "paper");
  const std::array<ReplayEpisode, 1> episodes{replayOf(*e, "paper")};
  const nlohmann::ordered_json data = replayData(e->truth, e->coverable, episodes);
  Columns c(data["episodes"][0]["decisions"]);
  const std::uint64_t width = static_cast<std::uint64_t>(e->truth.width());
  const auto cell = [width](std::uint64_t i) {
    return Cell{static_cast<int>(i % width), static_cast<int>(i / width)};
  };
  ASSERT_EQ(c.count, e->trace.originals.size());
  ASSERT_EQ(static_cast<std::int64_t>(c.count), e->record.decisions);
  for (const char* key : {"step", "agent", "chosen", "flags", "sampled_counts",
                          "frontier_added_counts", "frontier_removed_counts", "candidate_counts"}) {
    ASSERT_EQ(c.ints[key].size(), c.count) << key;
  }
  // Candidate terms are written at 9 significant digits.
  const auto same = [](double stored, double value) {
    return std::fabs(stored - value) <= 1e-8 * std::max(1.0, std::fabs(value));
  };
  std::vector<std::uint64_t> frontier;
  std::size_t at_sampled = 0, at_added = 0, at_removed = 0, at_candidate = 0;
  std::uint64_t step = 0;
  for (std::size_t k = 0; k < c.count; ++k) {
    const Decision& d = e->trace.originals[k];
    step += c.ints["step"][k];
    EXPECT_EQ(static_cast<std::int64_t>(step), e->trace.records[k].step);
    const Cell agent = cell(c.ints["agent"][k]);
    EXPECT_EQ(agent, e->record.trajectory[step]);
    EXPECT_EQ(static_cast<int>(c.ints["chosen"][k]) - 1, d.chosen);
    EXPECT_EQ(c.ints["flags"][k], (d.fallback ? 1U : 0U) | (d.exhaustive ? 2U : 0U));
    EXPECT_EQ(e->trace.records[k].chosenPath(), d.best() ? d.best()->path : std::vector<Cell>{});
    ASSERT_EQ(c.ints["sampled_counts"][k], d.sampled.size());
    for (const Cell s : d.sampled) EXPECT_EQ(cell(c.ints["sampled"][at_sampled++]), s);
    ASSERT_EQ(c.ints["candidate_counts"][k], d.candidates.size());
    for (const Candidate& cand : d.candidates) {
      const std::size_t i = at_candidate++;
      EXPECT_EQ(cell(c.ints["point"][i]), cand.point);
      EXPECT_TRUE(same(c.numbers["h1"][i], cand.h1));
      EXPECT_TRUE(same(c.numbers["h2"][i], cand.h2));
      EXPECT_TRUE(same(c.numbers["h3"][i], cand.h3)) << c.numbers["h3"][i] << " vs " << cand.h3;
      EXPECT_TRUE(same(c.numbers["h4"][i], cand.h4));
      EXPECT_TRUE(same(c.numbers["score"][i], cand.score));
      ASSERT_LT(i, c.paths.size());
      EXPECT_EQ(decodeMoves(agent, c.paths[i]), cand.path) << k;
    }
    // The frontier: the previous decision's, with the cells added and removed
    // (sorted row-major indices, the first absolute and then the gaps).
    const auto take = [&](const char* key, std::size_t n, std::size_t& at) {
      std::vector<std::uint64_t> v;
      for (std::size_t i = 0; i < n; ++i, ++at) {
        v.push_back(i == 0 ? c.ints[key][at] : v.back() + c.ints[key][at]);
      }
      return v;
    };
    const auto added = take("frontier_added", c.ints["frontier_added_counts"][k], at_added);
    const auto removed = take("frontier_removed", c.ints["frontier_removed_counts"][k], at_removed);
    std::vector<std::uint64_t> next;
    std::set_union(frontier.begin(), frontier.end(), added.begin(), added.end(),
                   std::back_inserter(next));
    frontier.clear();
    std::set_difference(next.begin(), next.end(), removed.begin(), removed.end(),
                        std::back_inserter(frontier));
    std::vector<std::uint64_t> expected;
    for (const Cell f : d.frontier)
      expected.push_back(static_cast<std::uint64_t>(f.y) * width + f.x);
    std::sort(expected.begin(), expected.end());
    expected.erase(std::unique(expected.begin(), expected.end()), expected.end());
    EXPECT_EQ(frontier, expected) << "decision " << k;
  }
  EXPECT_EQ(at_candidate, c.ints["point"].size());
  EXPECT_EQ(at_candidate, c.paths.size());
  EXPECT_EQ(at_sampled, c.ints["sampled"].size());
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

// Above the threshold the data is deflated, and reads back the same.
TEST(ReplayDocumentTest, DeflatedDataReadsBack) {
  const auto e = runOne(7);
  const ReplayEpisode episode = replayOf(*e);
  const nlohmann::ordered_json data = replayData(e->truth, e->coverable, std::span(&episode, 1));
  testing::TempDir dir("replay-deflate");
  const std::string plain = replayHtml(data, "x");
  const std::string packed = replayHtml(data, "x", 0);
  EXPECT_NE(packed.find("data-encoding=\"deflate\""), std::string::npos);
  EXPECT_LT(packed.size(), plain.size());
  std::ofstream(dir.path() / "packed.html", std::ios::binary) << packed;
  EXPECT_EQ(readReplayData(dir.path() / "packed.html"), data);
  std::string damaged = packed;
  damaged[damaged.find("data-encoding") + 60] ^= 1;
  std::ofstream(dir.path() / "damaged.html", std::ios::binary) << damaged;
  EXPECT_THROW(readReplayData(dir.path() / "damaged.html"), Error);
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
