// H4 readings (issue 10): which readings the sweep leaves out and why, checked
// against seeded episodes; the fire-rate observer; the job params of the
// default reading frozen, and the config keys of the others.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>

#include "scout/core/error.hpp"
#include "scout/experiment/jobs.hpp"
#include "scout/grid/random_rectangles.hpp"
#include "scout/grid/start_cell.hpp"
#include "scout/planner/planner_registry.hpp"
#include "scout/rollout/planner_factory.hpp"
#include "studies/paper/h4.hpp"

namespace scout::paper {
namespace {

using namespace experiment;

PocketFilterReading named(const std::string& name) { return parseReading(name); }

TEST(H4Readings, FortyEightOfNinetySixAreSweptInThePapersWorld) {
  EXPECT_EQ(allReadings().size(), 96u);
  const std::vector<PocketFilterReading> swept = sweptReadings();
  EXPECT_EQ(swept.size(), 48u);
  EXPECT_EQ(swept.front(), PocketFilterReading{});  // today's reading is swept, first
  std::set<std::string> names;
  for (const PocketFilterReading& r : swept) names.insert(readingName(r));
  EXPECT_EQ(names.size(), 48u);
}

TEST(H4Readings, VerdictsOfTheKnownCases) {
  using Kind = ReadingVerdict::Kind;
  // The paper's literal temp_mask: F1 and F2 always fire.
  EXPECT_EQ(classifyReading(named("temp.any.all.explored.ge")).kind, Kind::Constant);
  // "higher than": F1 never fires, so "all" never does.
  EXPECT_EQ(classifyReading(named("current.all.all.explored.gt")).kind, Kind::Constant);
  EXPECT_EQ(classifyReading(named("temp-without-point.any.all.explored.ge")).kind, Kind::Constant);
  const ReadingVerdict count = classifyReading(named("temp.count.all.explored.ge"));
  EXPECT_EQ(count.kind, Kind::SameAs);
  EXPECT_EQ(readingName(count.same_as), "temp.any.larger.explored.ge");
  const ReadingVerdict single = classifyReading(named("current.fraction.larger.free.gt"));
  EXPECT_EQ(single.kind, Kind::SameAs);
  EXPECT_EQ(readingName(single.same_as), "current.any.larger.free.gt");
  // With free counting a known obstacle empties a cell: nothing is always full.
  EXPECT_EQ(classifyReading(named("temp.any.all.free.ge")).kind, Kind::Swept);
  EXPECT_EQ(classifyReading(named("temp.fraction.all.explored.ge")).kind, Kind::Swept);
  // With r = 1 (side 3) temp_mask fills no filter: the literal reading varies.
  EXPECT_EQ(classifyReading(named("temp.any.all.explored.ge"), 3).kind, Kind::Swept);
}

struct EpisodeOutcome {
  H4FireStats stats;
  std::vector<Cell> trajectory;
};

EpisodeOutcome runReading(const PocketFilterReading& r, std::uint64_t seed) {
  RandomRectanglesParams maps;
  maps.width = maps.height = 30;
  const OccupancyGrid truth = generateRandomRectangles(maps, seed);
  const Cell start = *drawStartCell(truth, seed);
  PlannerConfig config = defaultPlannerConfig("paper");
  config.frontier.evaluator.weights = {1, 12, 0, 20};
  config.frontier.evaluator.filter_mask = r.mask;
  config.frontier.evaluator.filters.combine = r.combine;
  config.frontier.evaluator.filters.set = r.set;
  config.frontier.evaluator.filters.counts = r.counts;
  config.frontier.evaluator.filters.compare = r.compare;
  const SensorModel sensor{SensorShape::Square, 3, false};
  const auto planner = makePlanner(config, sensor);
  EpisodeParams params;
  params.sensor = sensor;
  params.seed = seed;
  H4FireObserver observer(config.frontier.evaluator.weights);
  EpisodeOutcome out;
  out.trajectory = runEpisode(truth, start, *planner, params, &observer).trajectory;
  out.stats = observer.stats();
  return out;
}

// The proofs behind classifyReading(), checked on seeded episodes of the
// paper's world: a constant reading never gives two candidates different H4,
// a swept one (of those that fire often) does, and a reading marked SameAs
// walks its twin's path.
TEST(H4Readings, VerdictsHoldOnSeededEpisodes) {
  for (const PocketFilterReading& r : allReadings()) {
    const ReadingVerdict v = classifyReading(r);
    H4FireStats stats;
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const EpisodeOutcome a = runReading(r, seed);
      stats.add(a.stats);
      if (v.kind == ReadingVerdict::Kind::SameAs) {
        EXPECT_EQ(a.trajectory, runReading(v.same_as, seed).trajectory)
            << readingName(r) << " vs " << readingName(v.same_as) << ", seed " << seed;
      }
    }
    ASSERT_GT(stats.decisions, 0);
    if (v.kind == ReadingVerdict::Kind::Constant) {
      EXPECT_EQ(stats.varied, 0) << readingName(r) << ": " << v.reason;
      EXPECT_EQ(stats.changed, 0) << readingName(r);
    } else if (r.counts == PocketFilterCounts::Explored && r.combine != PocketFilterCombine::All) {
      // One filter firing is enough here, and on explored cells it does in
      // every few decisions. Readings that need every filter at once, or
      // windows free of known obstacles, fire too rarely on three short
      // episodes to be checked this way (pocket_filter_test.cpp draws them).
      EXPECT_GT(stats.varied, 0) << readingName(r) << " never varied";
    }
  }
}

TEST(H4Readings, ObserverCountsFiresAndChangedDecisions) {
  Decision d;
  d.candidates.resize(3);
  // Without H4 candidate 0 wins (score 5); with delta 10 candidate 2 does.
  d.candidates[0].h1 = 5;
  d.candidates[1].h1 = 4;
  d.candidates[1].h4 = 0;
  d.candidates[2].h1 = 3;
  d.candidates[2].h4 = 1;
  d.chosen = 2;
  H4FireObserver observer({1, 0, 0, 10});
  const Belief belief(4, 4);
  observer.onDecision(d, belief, Cell{0, 0}, 0);
  d.chosen = 0;
  d.candidates[2].h4 = 0;
  observer.onDecision(d, belief, Cell{0, 0}, 0);
  const H4FireStats& s = observer.stats();
  EXPECT_EQ(s.decisions, 2);
  EXPECT_EQ(s.candidates, 6);
  EXPECT_EQ(s.fired, 1);
  EXPECT_EQ(s.any_fired, 1);
  EXPECT_EQ(s.varied, 1);
  EXPECT_EQ(s.changed, 1);
  EXPECT_DOUBLE_EQ(s.firedShare(), 100.0 / 6);
  EXPECT_DOUBLE_EQ(s.changedShare(), 50);
}

const char* kConfig = R"(
episodes = 1
[[map_sets]]
name = "m"
base_seed = 5
generator = "rectangles"
size = 20
count = 1
[[planners]]
name = "p"
planner = "paper"
)";

// Golden: the params of a default paper planner's job, as every database made
// before the reading options stores them. A change here invalidates them all.
TEST(H4Readings, DefaultJobParamsAreFrozen) {
  const ExperimentConfig c = parseExperimentConfig(kConfig, "exp.toml", ".");
  const std::vector<Job> jobs = expandJobs(c);
  ASSERT_EQ(jobs.size(), 1u);
  const nlohmann::ordered_json params = nlohmann::ordered_json::parse(jobs[0].params);
  EXPECT_EQ(params["planner"].dump(),
            R"({"label":"p","name":"paper","alpha":1.0,"beta":12.0,"gamma":0.0,"delta":20.0,)"
            R"("N":15,"k":12,"filter_mask":"current","filter_sizes":[5,7,9],)"
            R"("filter_thresholds":[24,47,78],"reference":false})");
  // The same planner with every option spelled out at its default: the same jobs.
  const ExperimentConfig spelled = parseExperimentConfig(
      std::string(kConfig) +
          "filter_mask = \"current\"\nfilter_combine = \"any\"\nfilter_set = \"all\"\n"
          "filter_counts = \"explored\"\nfilter_compare = \"ge\"\n",
      "exp.toml", ".");
  EXPECT_EQ(expandJobs(spelled)[0].params, jobs[0].params);
}

TEST(H4Readings, ConfigKeysSetTheReadingAndOnlyNewValuesEnterTheParams) {
  const ExperimentConfig c = parseExperimentConfig(
      std::string(kConfig) +
          "filter_mask = \"temp-without-point\"\nfilter_combine = \"fraction\"\n"
          "filter_set = \"larger\"\nfilter_counts = \"free\"\nfilter_compare = \"gt\"\n",
      "exp.toml", ".");
  const EvaluatorParams& e = c.planners[0].config.frontier.evaluator;
  EXPECT_EQ(readingName({e.filter_mask, e.filters.combine, e.filters.set, e.filters.counts,
                         e.filters.compare}),
            "temp-without-point.fraction.larger.free.gt");
  const nlohmann::json params = nlohmann::json::parse(expandJobs(c)[0].params);
  EXPECT_EQ(params["planner"]["filter_mask"], "temp-without-point");
  EXPECT_EQ(params["planner"]["filter_combine"], "fraction");
  EXPECT_EQ(params["planner"]["filter_set"], "larger");
  EXPECT_EQ(params["planner"]["filter_counts"], "free");
  EXPECT_EQ(params["planner"]["filter_compare"], "gt");
  // filter_reading sets all five at once; configToToml round-trips it.
  const ExperimentConfig composite = parseExperimentConfig(
      std::string(kConfig) + "filter_reading = \"temp-without-point.fraction.larger.free.gt\"\n",
      "exp.toml", ".");
  EXPECT_EQ(expandJobs(composite)[0].params, expandJobs(c)[0].params);
  EXPECT_EQ(expandJobs(parseExperimentConfig(configToToml(c), "round.toml", "."))[0].params,
            expandJobs(c)[0].params);
}

TEST(H4Readings, ConfigErrorsNameTheKeyAndTheAllowedValues) {
  try {
    parseExperimentConfig(std::string(kConfig) + "filter_combine = \"most\"\n", "exp.toml", ".");
    FAIL() << "no error";
  } catch (const ParseError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("filter_combine"), std::string::npos) << what;
    EXPECT_NE(what.find("\"fraction\""), std::string::npos) << what;
    EXPECT_EQ(e.line(), 12u);
  }
  EXPECT_THROW(parseExperimentConfig(std::string(kConfig) +
                                         "filter_reading = \"current.any.all.explored.ge\"\n"
                                         "filter_set = \"all\"\n",
                                     "exp.toml", "."),
               ParseError);
}

}  // namespace
}  // namespace scout::paper
