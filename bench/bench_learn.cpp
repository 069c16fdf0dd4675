// The learned H3: oracle labels per second at T = 1, 2, 3 on the paper's 50 x 50
// maps, and planner decisions per second with H3 on (the shipped model).
#include <benchmark/benchmark.h>

#include <filesystem>

#include "scout/episode/episode.hpp"
#include "scout/grid/random_rectangles.hpp"
#include "scout/grid/start_cell.hpp"
#include "scout/learn/model.hpp"
#include "scout/learn/oracle.hpp"
#include "scout/planner/planner_registry.hpp"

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
  auto planner = makePlanner(config, SensorModel{}, model.get());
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
