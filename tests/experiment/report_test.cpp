#include "scout/experiment/report.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

#include "experiment_test_support.hpp"
#include "scout/core/error.hpp"

namespace scout::experiment {
namespace {

using testing::TempFolder;
namespace fs = std::filesystem;

// A hand-made database: planners b (the baseline) and v on three 10 x 10 maps,
// three planned episodes each. Steps:
//   b: map 0 {100, 100}, map 1 {190, 210}, map 2 {300, 300}   (episode 2 not run)
//   v: map 0 {90, 90},   map 1 {180, 200}, map 2 {260, 280, failed}
// Per-map means b = 100, 200, 300 and v = 90, 190, 270.
void makeFixture(const fs::path& db) {
  std::vector<Job> jobs;
  for (const char* planner : {"b", "v"}) {
    for (int map = 0; map < 3; ++map) {
      for (int e = 0; e < 3; ++e) {
        Job j;
        j.map_set = "s";
        j.map_group = "10x10";
        j.map_index = map;
        j.planner = planner;
        j.episode = e;
        j.key = "s/10x10/" + std::to_string(map) + "/" + planner + "/" + std::to_string(e);
        j.params = "{}";
        jobs.push_back(j);
      }
    }
  }
  ResultStore store(db, ResultStore::Mode::Create);
  StoreMeta meta;
  meta.config_name = "fixture";
  meta.planners = {"b", "v"};
  meta.map_sets = {"s"};
  meta.baselines = {{"v", "b"}};
  store.initialize(jobs, meta);
  const auto put = [&](const std::string& planner, int map, int e, std::int64_t steps,
                       bool success = true) {
    const Job* job = nullptr;
    for (const Job& j : jobs) {
      if (j.planner == planner && j.map_index == map && j.episode == e) job = &j;
    }
    EpisodeRecord r;
    r.status = success ? EpisodeStatus::Success : EpisodeStatus::StepCap;
    r.failure = success ? "" : "step cap of 5000 reached";
    r.steps = steps;
    r.diagonal_steps = planner == "v" ? steps / 10 : 0;  // v moves diagonally a tenth of the time
    r.coverable = 50;
    r.covered.assign(static_cast<std::size_t>(steps) + 1, 10);
    r.covered.back() = success ? 50 : 40;
    r.steps_to = {steps / 2, steps - 10, steps - 1, success ? steps : -1};
    store.insert(*job, 10, 10, Cell{0, 0}, r);
  };
  put("b", 0, 0, 100);
  put("b", 0, 1, 100);
  put("b", 1, 0, 190);
  put("b", 1, 1, 210);
  put("b", 2, 0, 300);
  put("b", 2, 1, 300);
  put("v", 0, 0, 90);
  put("v", 0, 1, 90);
  put("v", 1, 0, 180);
  put("v", 1, 1, 200);
  put("v", 2, 0, 260);
  put("v", 2, 1, 280);
  put("v", 2, 2, 5000, false);
}

TEST(ReportTest, MuSigmaSAndIntervalsByHand) {
  TempFolder dir;
  makeFixture(dir / "r.sqlite");
  const Report report = buildReport(ResultStore(dir / "r.sqlite", ResultStore::Mode::ReadOnly));
  EXPECT_EQ(report.jobs, 18u);
  EXPECT_EQ(report.results, 13u);
  ASSERT_EQ(report.rows.size(), 2u);
  const GroupStats& b = report.rows[0];
  const GroupStats& v = report.rows[1];
  EXPECT_EQ(b.planner, "b");
  EXPECT_EQ(b.planned, 9u);
  EXPECT_EQ(b.episodes, 6u);
  EXPECT_EQ(b.failed, 0u);
  EXPECT_EQ(b.maps, 3u);
  EXPECT_NEAR(b.mu, 200, 1e-12);
  EXPECT_NEAR(b.sigma, (100.0 * 100 + 200 * 200 + 300 * 300) / 3 - 200 * 200, 1e-9);  // 6666.67
  // SE over maps: sample sd of {100, 200, 300} is 100.
  EXPECT_NEAR(b.mu_interval.se, 100 / std::sqrt(3.0), 1e-9);
  EXPECT_NEAR(b.mu_interval.lo, 200 - 4.302652730 * 100 / std::sqrt(3.0), 1e-6);
  EXPECT_TRUE(b.baseline.empty());
  // Steps to 90 %: per-map means of steps/2 = 50, 100, 150.
  EXPECT_NEAR(b.steps_to[0], 100, 1e-12);

  EXPECT_EQ(v.failed, 1u);  // reported ...
  EXPECT_EQ(v.failed_by_status, (std::map<std::string, std::size_t>{{"step_cap", 1}}));
  EXPECT_TRUE(b.failed_by_status.empty());
  EXPECT_EQ(v.episodes, 7u);
  EXPECT_NEAR(v.mu, 550.0 / 3, 1e-9);  // ... and not averaged in
  EXPECT_NEAR(v.sigma, (90.0 * 90 + 190 * 190 + 270 * 270) / 3 - (550.0 / 3) * (550.0 / 3), 1e-9);
  EXPECT_EQ(v.baseline, "b");
  EXPECT_EQ(v.pairs, 3u);
  EXPECT_NEAR(v.improvement.s, 25.0 / 3, 1e-12);
  EXPECT_NEAR(v.improvement.lo, 0.8694284, 1e-6);
  EXPECT_NEAR(v.improvement.hi, 15.7972382, 1e-6);
  EXPECT_NEAR(v.difference.mean, 50.0 / 3, 1e-12);
  // Differences 10, 10, 30: tied ranks 1.5, 1.5, 3, all positive: p = 2 / 8.
  EXPECT_TRUE(v.wilcoxon.exact);
  EXPECT_EQ(v.wilcoxon.w_plus, 6);
  EXPECT_NEAR(v.wilcoxon.p, 0.25, 1e-15);

  // A baseline override.
  const Report swapped = buildReport(ResultStore(dir / "r.sqlite", ResultStore::Mode::ReadOnly),
                                     ReportOptions{0.95, "v"});
  EXPECT_EQ(swapped.rows[0].baseline, "v");
  EXPECT_NEAR(swapped.rows[0].improvement.s, (550.0 / 3 - 200) / (550.0 / 3) * 100, 1e-9);
  EXPECT_TRUE(swapped.rows[1].baseline.empty());
}

// The fixture with optima at the start (0, 0) of each map: map 0 LB 80 UB 90,
// map 1 LB 160 UB 200, map 2 LB 200 UB 250 (and rows of other settings that
// must not count).
void addOptima(const fs::path& db) {
  ResultStore store(db, ResultStore::Mode::Existing);
  store.setMeta("optimum", R"({"params_hash":"h","params":{}})");
  const std::int64_t lb[3] = {80, 160, 200};
  const std::int64_t ub[3] = {90, 200, 250};
  for (int map = 0; map < 3; ++map) {
    const std::string fp = "f" + std::to_string(map);
    store.recordMapFingerprint("s", "10x10", map, fp);
    OptimumRow row;
    row.map_fingerprint = fp;
    row.start = Cell{0, 0};
    row.params_hash = "h";
    row.params = "{}";
    row.feasible = true;
    row.lb = lb[map];
    row.ub = ub[map];
    row.lp_status = "optimal";
    row.limited = map == 2;
    EXPECT_TRUE(store.insertOptimum(row));
    EXPECT_FALSE(store.insertOptimum(row));  // kept, not duplicated
    row.params_hash = "other";
    row.lb = row.ub = 1;
    EXPECT_TRUE(store.insertOptimum(row));
  }
}

TEST(ReportTest, StepsOverTheOptimumByHand) {
  TempFolder dir;
  makeFixture(dir / "r.sqlite");
  {
    const Report none = buildReport(ResultStore(dir / "r.sqlite", ResultStore::Mode::ReadOnly));
    EXPECT_FALSE(none.has_optimum);
    EXPECT_EQ(reportMarkdown(none).find("How far from optimal"), std::string::npos);
  }
  addOptima(dir / "r.sqlite");
  const Report report = buildReport(ResultStore(dir / "r.sqlite", ResultStore::Mode::ReadOnly));
  ASSERT_TRUE(report.has_optimum);
  const OptimumRatios& b = report.rows[0].optimum;
  const OptimumRatios& v = report.rows[1].optimum;
  // b: steps / UB per map 100/90, (190 + 210)/2/200 = 1, 300/250 = 1.2;
  // steps / LB 1.25, 1.25, 1.5.
  EXPECT_EQ(b.maps, 3u);
  EXPECT_EQ(b.limited, 1u);
  EXPECT_NEAR(b.to_ub.mean, (100.0 / 90 + 1 + 1.2) / 3, 1e-12);
  EXPECT_NEAR(b.to_lb.mean, 4.0 / 3, 1e-12);
  const double sd_lb =
      std::sqrt(((1.25 - 4.0 / 3) * (1.25 - 4.0 / 3) * 2 + (1.5 - 4.0 / 3) * (1.5 - 4.0 / 3)) / 2);
  EXPECT_NEAR(b.to_lb.lo, 4.0 / 3 - 4.302652730 * sd_lb / std::sqrt(3.0), 1e-6);
  EXPECT_NEAR(b.to_lb.hi, 4.0 / 3 + 4.302652730 * sd_lb / std::sqrt(3.0), 1e-6);
  EXPECT_NEAR(b.lb, 440.0 / 3, 1e-12);
  EXPECT_NEAR(b.ub, 180, 1e-12);
  EXPECT_NEAR(b.gap, (10.0 / 90 + 0.2 + 0.2) / 3, 1e-12);
  // v: the failed episode is left out: 90/90, 190/200, 270/250.
  EXPECT_EQ(v.maps, 3u);
  EXPECT_NEAR(v.to_ub.mean, (1 + 0.95 + 1.08) / 3, 1e-12);
  EXPECT_NEAR(v.to_lb.mean, (90.0 / 80 + 190.0 / 160 + 270.0 / 200) / 3, 1e-12);

  const std::string md = reportMarkdown(report);
  EXPECT_NE(md.find("## How far from optimal"), std::string::npos) << md;
  EXPECT_NE(md.find("| s | 10x10 | b | 3 (1 limited) | 146.7 | 180.0 | 17.0 | 1.104 | ["),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| 1.333 | [0.975, 1.692] |"), std::string::npos) << md;
  const nlohmann::json j = nlohmann::json::parse(reportJson(report));
  EXPECT_TRUE(j["optimum"].get<bool>());
  EXPECT_NEAR(j["rows"][0]["optimum"]["steps_over_lb"].get<double>(), 4.0 / 3, 1e-12);
  EXPECT_NEAR(j["rows"][0]["optimum"]["steps_over_lb_interval"][0].get<double>(), b.to_lb.lo,
              1e-12);
  EXPECT_NEAR(j["rows"][1]["optimum"]["steps_over_ub"].get<double>(), v.to_ub.mean, 1e-12);
  EXPECT_EQ(j["rows"][0]["optimum"]["maps"].get<int>(), 3);
  const std::string csv = reportCsv(report);
  EXPECT_NE(csv.find(",opt_maps,opt_lb,opt_ub,opt_gap,steps_over_ub,"), std::string::npos);
}

TEST(ReportTest, TravelIsTheMetricWhenAsked) {
  TempFolder dir;
  makeFixture(dir / "r.sqlite");
  ReportOptions options;
  options.metric = ReportMetric::Travel;
  const Report report =
      buildReport(ResultStore(dir / "r.sqlite", ResultStore::Mode::ReadOnly), options);
  EXPECT_EQ(report.metric, ReportMetric::Travel);
  ASSERT_EQ(report.rows.size(), 2u);
  EXPECT_NEAR(report.rows[0].mu, 200, 1e-12);  // b: every step straight
  // v: a step in ten diagonal, so travel = steps (0.9 + 0.1 sqrt 2) per map.
  const double per_step = 0.9 + 0.1 * std::sqrt(2.0);
  EXPECT_NEAR(report.rows[1].mu, 550.0 / 3 * per_step, 1e-9);
  EXPECT_NEAR(report.rows[1].improvement.s, (200 - 550.0 / 3 * per_step) / 200 * 100, 1e-9);
  EXPECT_NE(reportMarkdown(report).find("per-map mean travel distance"), std::string::npos);
  EXPECT_EQ(parseReportMetric("travel"), ReportMetric::Travel);
  EXPECT_THROW(parseReportMetric("distance"), ParameterError);
}

TEST(ReportTest, BandsFollowTheCurves) {
  TempFolder dir;
  makeFixture(dir / "r.sqlite");
  const Report report = buildReport(ResultStore(dir / "r.sqlite", ResultStore::Mode::ReadOnly));
  ASSERT_EQ(report.bands.size(), 2u);
  const CoverageBand& b = report.bands[0];
  EXPECT_EQ(b.steps.front(), 0);
  EXPECT_EQ(b.steps.back(), 300);
  EXPECT_NEAR(b.mean.front(), 20, 1e-12);  // 10 of 50 cells
  EXPECT_NEAR(b.mean.back(), 100, 1e-12);  // every episode finished
  EXPECT_LE(b.steps.size(), 200u);
}

TEST(ReportTest, WritesTablesAndExplainsMissingMatplotlib) {
  TempFolder dir;
  makeFixture(dir / "r.sqlite");
  const Report report = buildReport(ResultStore(dir / "r.sqlite", ResultStore::Mode::ReadOnly));
  const std::string md = reportMarkdown(report);
  EXPECT_NE(md.find("| s | 10x10 | v | 3 | 7 of 9 (!) | 1 (!) | 183.3 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| b (3 maps) | 8.33 | [0.87, 15.80] | 0.2500 |"), std::string::npos) << md;
  EXPECT_NE(md.find("By kind: step_cap 1."), std::string::npos) << md;
  PlotOptions plots;
  plots.python = "/nonexistent/python3";
  const WrittenReport written = writeReport(report, dir / "out", plots);
  EXPECT_FALSE(written.plotted);
  EXPECT_NE(written.plot_message.find("matplotlib"), std::string::npos) << written.plot_message;
  for (const char* name : {"report.md", "summary.csv", "summary.json", "coverage_bands.csv"}) {
    EXPECT_TRUE(fs::exists(dir / "out" / name)) << name;
  }
  std::ifstream json(dir / "out" / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(json);
  EXPECT_EQ(j["rows"][1]["comparison"]["baseline"], "b");
  EXPECT_NEAR(j["rows"][1]["comparison"]["s"].get<double>(), 25.0 / 3, 1e-9);
}

// report.md links two episodes of each row to their replays: the successful
// episode with the median steps and the one with the most.
TEST(ReportTest, LinksMedianAndLongestEpisodesToReplays) {
  TempFolder dir;
  makeFixture(dir / "r.sqlite");
  const ResultStore store(dir / "r.sqlite", ResultStore::Mode::ReadOnly);
  const Report report = buildReport(store);
  const std::vector<ResultRow> rows = store.results();
  const std::string md = reportMarkdown(report);
  EXPECT_NE(md.find("## Replays"), std::string::npos) << md;
  for (const GroupStats& g : report.rows) {
    std::vector<std::pair<std::int64_t, std::string>> steps;
    for (const ResultRow& r : rows) {
      if (r.planner == g.planner && r.map_group == g.map_group && r.success()) {
        steps.emplace_back(r.steps, r.job_key);
      }
    }
    ASSERT_FALSE(steps.empty());
    std::sort(steps.begin(), steps.end());
    EXPECT_EQ(g.median_job, steps[(steps.size() - 1) / 2].second);
    EXPECT_EQ(g.longest_job, steps.back().second);
    EXPECT_NE(md.find("(" + replayFolder(g.median_job) + "/replay.html)"), std::string::npos);
    EXPECT_EQ(replayFolder(g.median_job).find('/', 8), std::string::npos);
  }
  const nlohmann::json j = nlohmann::json::parse(reportJson(report));
  EXPECT_EQ(j["rows"][0]["replay_jobs"]["median"], report.rows[0].median_job);
}

}  // namespace
}  // namespace scout::experiment
