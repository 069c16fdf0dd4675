// The learned H3: oracle labels per second at T = 1, 2, 3 on the paper's 50 x 50
// maps, and planner decisions per second with H3 on (the shipped model).
#include <benchmark/benchmark.h>

#include <filesystem>

#include "scout/episode/episode.hpp"
#include "scout/grid/random_rectangles.hpp"
#include "scout/grid/start_cell.hpp"
#include "scout/learn/model.hpp"
#include "scout/learn/oracle.hpp"
#include "scout/learn/pooled_state.hpp"
#include "scout/learn/state.hpp"
#include "scout/planner/planner_registry.hpp"
#include "scout/rollout/planner_factory.hpp"

namespace {

using namespace scout;

struct Snapshot {
  Mask mask;
  Cell agent;
  std::vector<Cell> points;
};

class Recorder final : public EpisodeObserver {
 public:
  void onDecision(const Decision& d, const Belief& b, Cell agent, std::int64_t) override {
    if (count_++ % 10 != 0 || d.candidates.empty()) return;
    Snapshot& s = snapshots.emplace_back();
    s.mask = b.mask();
    s.agent = agent;
    for (const Candidate& c : d.candidates) s.points.push_back(c.point);
  }
  std::vector<Snapshot> snapshots;

 private:
  int count_ = 0;
};

// Labels of whole decisions (all their candidates) met in a paper-planner
// episode on a 50 x 50 map; args: T, oracle threads.
void BM_OracleLabels(benchmark::State& state) {
  const OccupancyGrid truth = generateRandomRectangles(RandomRectanglesParams{}, 11);
  const Cell start = *drawStartCell(truth, 11);
  auto planner = makePlanner(defaultPlannerConfig("paper"), SensorModel{});
  Recorder recorder;
  runEpisode(truth, start, *planner, EpisodeParams{}, &recorder);
  learn::OracleParams p;
  p.horizon = static_cast<int>(state.range(0));
  p.threads = static_cast<int>(state.range(1));
  learn::Oracle oracle(truth, start, p);
  std::size_t next = 0;
  std::int64_t labels = 0;
  std::vector<double> out;
  for (auto _ : state) {
    const Snapshot& s = recorder.snapshots[next++ % recorder.snapshots.size()];
    out.resize(s.points.size());
    oracle.labelAll(s.mask, s.agent, s.points, next, out);
    benchmark::DoNotOptimize(out.data());
    labels += static_cast<std::int64_t>(s.points.size());
  }
  state.counters["labels/s"] =
      benchmark::Counter(static_cast<double>(labels), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_OracleLabels)
    ->Args({1, 1})
    ->Args({2, 1})
    ->Args({3, 1})
    ->Args({3, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// H3 alone on the decisions of a paper-planner episode (50 x 50, shipped
// model, one libtorch thread), per decision of about 15 candidates:
// arg 0: LearnedModel::predict, the planner's path (for the pooled network:
// the direct pooled cut and scout's own forward pass); arg 1: the 50 x 50
// cut and libtorch's forward pass (the reference); arg 2: the fast pooled cut
// only. Each recorded decision has a belief of its own, so the cutter rebuilds
// its padded copy every time (in an episode it follows the explored log).
void BM_H3PerDecision(benchmark::State& state) {
  if (!std::filesystem::exists(SCOUT_DEFAULT_MODEL)) {
    state.SkipWithError("no shipped model (make model)");
    return;
  }
  auto model = learn::loadModel(SCOUT_DEFAULT_MODEL, {40, 1});
  const OccupancyGrid truth = generateRandomRectangles(RandomRectanglesParams{}, 11);
  const Cell start = *drawStartCell(truth, 11);
  auto planner = makePlanner(defaultPlannerConfig("paper"), SensorModel{});
  struct Recorded {
    Belief belief;
    std::vector<Candidate> candidates;
  };
  struct AllDecisions final : EpisodeObserver {
    void onDecision(const Decision& d, const Belief& b, Cell, std::int64_t) override {
      if (!d.candidates.empty()) decisions.push_back({b, d.candidates});
    }
    std::vector<Recorded> decisions;
  } recorder;
  runEpisode(truth, start, *planner, EpisodeParams{}, &recorder);
  const auto mode = state.range(0);
  learn::PooledStateCutter cutter(40);
  std::vector<double> out;
  std::vector<float> states;
  std::size_t next = 0;
  std::int64_t candidates = 0;
  for (auto _ : state) {
    const Recorded& r = recorder.decisions[next++ % recorder.decisions.size()];
    const std::size_t n = r.candidates.size();
    out.resize(n);
    if (mode == 0) {
      model->predict(r.belief, r.candidates, out);
    } else if (mode == 1) {
      states.resize(n * learn::kStateValues);
      for (std::size_t i = 0; i < n; ++i) {
        learn::extractState(
            r.belief, r.candidates[i], 40,
            std::span<float>(states.data() + i * learn::kStateValues, learn::kStateValues));
      }
      model->predictStates(states, out);
    } else {
      states.resize(n * learn::kPooledValues);
      cutter.cut(r.belief, r.candidates, states);
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::DoNotOptimize(states.data());
    candidates += static_cast<std::int64_t>(n);
  }
  state.counters["candidates/decision"] =
      static_cast<double>(candidates) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_H3PerDecision)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

// Whole episodes of the paper planner, 50 x 50, with H3 (gamma = 1, the
// shipped model, one libtorch thread) or without (arg 0).
void BM_DecisionWithH3(benchmark::State& state) {
  const bool h3 = state.range(0) != 0;
  std::unique_ptr<learn::LearnedModel> model;
  if (h3) {
    if (!std::filesystem::exists(SCOUT_DEFAULT_MODEL)) {
      state.SkipWithError("no shipped model (make model)");
      return;
    }
    model = learn::loadModel(SCOUT_DEFAULT_MODEL, {40, 1});
  }
  const OccupancyGrid truth = generateRandomRectangles(RandomRectanglesParams{}, 1);
  const Cell start = *drawStartCell(truth, 1);
  PlannerConfig config = defaultPlannerConfig("paper");
  config.frontier.evaluator.weights.gamma = h3 ? 1 : 0;
  auto planner = makePlanner(config, SensorModel{}, {.h3 = model.get()});
  std::uint64_t seed = 0;
  std::int64_t decisions = 0;
  double decision_time = 0;
  for (auto _ : state) {
    EpisodeParams ep;
    ep.seed = ++seed;
    const EpisodeRecord r = runEpisode(truth, start, *planner, ep);
    decisions += r.decisions;
    decision_time += r.decision_time_s;
  }
  state.counters["decisions/s"] = static_cast<double>(decisions) / decision_time;
  state.counters["us/decision"] = decision_time * 1e6 / static_cast<double>(decisions);
}
BENCHMARK(BM_DecisionWithH3)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
