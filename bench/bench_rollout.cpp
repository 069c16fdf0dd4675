// Beyond the paper: cost-to-go labels per second (the rollout oracle on the
// true map), and decisions of the learned planner (the shipped cost-to-go
// model) and of the clairvoyant bound, on the paper's 50 x 50 maps.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "scout/episode/episode.hpp"
#include "scout/grid/random_rectangles.hpp"
#include "scout/grid/start_cell.hpp"
#include "scout/io/map_file.hpp"
#include "scout/learn/cost_to_go_model.hpp"
#include "scout/rollout/planner_factory.hpp"
#include "scout/rollout/rollout.hpp"

namespace {

using namespace scout;

struct Recorded {
  Belief belief;
  Cell agent;
  std::vector<Candidate> candidates;
};

class Recorder final : public EpisodeObserver {
 public:
  void onDecision(const Decision& d, const Belief& b, Cell agent, std::int64_t) override {
    if (count_++ % 5 != 0 || d.candidates.size() < 2) return;
    decisions.push_back({b, agent, d.candidates});
  }
  std::vector<Recorded> decisions;

 private:
  int count_ = 0;
};

struct Episode {
  OccupancyGrid truth;
  Cell start;
};

Episode paperMap(std::uint64_t seed) {
  Episode e{generateRandomRectangles(RandomRectanglesParams{}, seed), {}};
  e.start = *drawStartCell(e.truth, startCellSeed(seed));
  return e;
}

// Cost-to-go labels of the recorded decisions of a cost-utility episode: every
// candidate rolled out to full coverage on the truth; arg: threads.
void BM_CostToGoLabels(benchmark::State& state) {
  const Episode e = paperMap(11);
  auto planner = makePlanner(defaultPlannerConfig("cost-utility"), SensorModel{});
  Recorder recorder;
  runEpisode(e.truth, e.start, *planner, EpisodeParams{}, &recorder);
  const CoverageTarget target = coverageTarget(e.truth, e.start, Connectivity::Four);
  RolloutEvaluator rollouts(defaultPlannerConfig("cost-utility"), SensorModel{}, 0, 1,
                            static_cast<int>(state.range(0)));
  std::size_t next = 0;
  std::int64_t labels = 0;
  std::vector<RolloutCost> costs;
  for (auto _ : state) {
    const Recorded& r = recorder.decisions[next++ % recorder.decisions.size()];
    costs.resize(r.candidates.size());
    rollouts.evaluate(RolloutMap{e.truth, target}, r.belief, r.agent, r.candidates, next, costs);
    benchmark::DoNotOptimize(costs.data());
    labels += static_cast<std::int64_t>(r.candidates.size());
  }
  state.counters["labels/s"] =
      benchmark::Counter(static_cast<double>(labels), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_CostToGoLabels)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// Whole episodes; counters give the mean time per decision. Arg 0: cost-utility
// 1:15, arg 1: learned (the shipped cost-to-go model), arg 2: the bound, arg 3:
// learned with N = 30, k = 24 (as configs/beyond.toml runs it).
void BM_Decision(benchmark::State& state) {
  const Episode e = paperMap(1);
  std::unique_ptr<learn::CostToGoModel> model;
  PlannerConfig config = defaultPlannerConfig("cost-utility");
  if (state.range(0) == 1 || state.range(0) == 3) {
    if (!std::filesystem::exists(SCOUT_DEFAULT_COST_TO_GO_MODEL)) {
      state.SkipWithError("no shipped cost-to-go model (make model-learned)");
      return;
    }
    model = learn::CostToGoModel::load(SCOUT_DEFAULT_COST_TO_GO_MODEL);
    config = defaultPlannerConfig("learned");
    if (state.range(0) == 3) {
      config.frontier.sampling.n = 30;
      config.frontier.sampling.k = 24;
    }
  } else if (state.range(0) == 2) {
    config = defaultPlannerConfig("bound");
  }
  auto planner = makePlanner(config, SensorModel{}, {model.get(), &e.truth});
  std::uint64_t seed = 0;
  std::int64_t decisions = 0;
  double decision_time = 0;
  for (auto _ : state) {
    EpisodeParams ep;
    ep.seed = ++seed;
    const EpisodeRecord r = runEpisode(e.truth, e.start, *planner, ep);
    decisions += r.decisions;
    decision_time += r.decision_time_s;
  }
  state.counters["us/decision"] = decision_time * 1e6 / static_cast<double>(decisions);
}
// A fixed number of episodes (seeds 1 .. 30): the mean over a number the
// library picks from the time taken mixes different episodes into different
// runs, and it varied by a factor of 1.5 between runs of the same binary.
BENCHMARK(BM_Decision)
    ->Arg(0)
    ->Arg(1)
    ->Arg(3)
    ->Iterations(30)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_Decision)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

// A decision on a DungeonMap (103.png of the shared folder's dev part) with the
// literature's laser and end rule, as configs/generalize.toml plays it:
// range(0) the planner (0 cost-utility 1:15, 1 nearest, 2 learned at N = 30,
// k = 24 with the nearest frontier's choice), range(1) the resolution (4: a
// quarter, 160 x 120, range 20, 360 beams, 16 cells left; 1: the published
// 640 x 480, range 80, 720 beams, 250 cells left). One episode per iteration
// from the marker start.
void BM_DungeonDecision(benchmark::State& state) {
  io::MapReadOptions read;
  read.downsample = static_cast<int>(state.range(1));
  const io::MapFile file =
      io::readMap(std::filesystem::path(SCOUT_DATA_DIR) / "dungeon/train/103.png", read);
  const OccupancyGrid truth = io::toTruth(file.cells);
  std::unique_ptr<learn::CostToGoModel> model;
  PlannerConfig config = defaultPlannerConfig(state.range(0) == 1 ? "nearest" : "cost-utility");
  if (state.range(0) == 2) {
    if (!std::filesystem::exists(SCOUT_DEFAULT_COST_TO_GO_MODEL)) {
      state.SkipWithError("no shipped cost-to-go model (make model-learned)");
      return;
    }
    model = learn::CostToGoModel::load(SCOUT_DEFAULT_COST_TO_GO_MODEL);
    config = defaultPlannerConfig("learned");
    config.frontier.sampling = {30, 24, true};
  }
  EpisodeParams ep;
  ep.sensor = SensorModel(SensorShape::Laser, 1);
  const bool full = state.range(1) == 1;
  ep.sensor.laser.range = full ? 80 : 20;
  ep.sensor.laser.beams = full ? 720 : 360;
  ep.done_unexplored = full ? 250 : 16;
  auto planner = makePlanner(config, ep.sensor, {model.get(), &truth});
  std::int64_t decisions = 0;
  double decision_time = 0;
  for (auto _ : state) {
    const EpisodeRecord r = runEpisode(truth, *file.start, *planner, ep);
    decisions += r.decisions;
    decision_time += r.decision_time_s;
  }
  state.counters["us/decision"] = decision_time * 1e6 / static_cast<double>(decisions);
  state.counters["decisions"] =
      static_cast<double>(decisions) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_DungeonDecision)
    ->Args({0, 4})
    ->Args({1, 4})
    ->Args({2, 4})
    ->Args({0, 1})
    ->Args({1, 1})
    ->Args({2, 1})
    ->Iterations(3)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The learned model alone on the recorded decisions of a learned episode at
// N = 30, k = 24: the features and the forward pass that the learned planner
// adds to a decision (every fifth decision is recorded).
void BM_CostToGoPredict(benchmark::State& state) {
  if (!std::filesystem::exists(SCOUT_DEFAULT_COST_TO_GO_MODEL)) {
    state.SkipWithError("no shipped cost-to-go model (make model-learned)");
    return;
  }
  const Episode e = paperMap(1);
  const auto model = learn::CostToGoModel::load(SCOUT_DEFAULT_COST_TO_GO_MODEL);
  PlannerConfig config = defaultPlannerConfig("learned");
  config.frontier.sampling.n = 30;
  config.frontier.sampling.k = 24;
  auto planner = makePlanner(config, SensorModel{}, {model.get(), &e.truth});
  Recorder recorder;
  runEpisode(e.truth, e.start, *planner, EpisodeParams{}, &recorder);
  std::vector<double> h3;
  for (auto _ : state) {
    for (const Recorded& r : recorder.decisions) {
      h3.resize(r.candidates.size());
      model->predict(r.belief, r.candidates, h3);
      benchmark::DoNotOptimize(h3.data());
    }
  }
  // Microseconds per decision: the inverted rate of decisions counted in
  // millionths (the same counter name as BM_Decision's, which the CSV output needs).
  state.counters["us/decision"] =
      benchmark::Counter(static_cast<double>(state.iterations()) *
                             static_cast<double>(recorder.decisions.size()) * 1e-6,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_CostToGoPredict)->Unit(benchmark::kMicrosecond)->UseRealTime();

}  // namespace
