#include "scout/experiment/paper.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "scout/core/error.hpp"
#include "scout/core/random.hpp"
#include "scout/experiment/statistics.hpp"

namespace scout::experiment {

std::string weightLabel(double alpha, double beta) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%g:%g", alpha, beta);
  return buffer;
}

PlannerSpec costUtilityPlanner(double alpha, double beta) {
  PlannerSpec p;
  p.label = weightLabel(alpha, beta);
  p.config = defaultPlannerConfig("cost-utility");
  p.config.frontier.evaluator.weights = {alpha, beta, 0, 0};
  p.config.frontier.sampling = {15, 12};
  return p;
}

MapSetSpec squareMapSet(const std::string& name, RandomRectanglesParams generator, int maps,
                        std::uint64_t base_seed) {
  MapSetSpec set;
  set.name = name;
  generator.width = generator.height = 50;
  set.generator.emplace(std::in_place_type<RandomRectanglesParams>, generator);
  set.sizes = {{50, 50}};
  set.count = maps;
  set.base_seed = base_seed;
  return set;
}

WorldParams paperWorld(StartPolicy start) {
  WorldParams w;
  w.sensor.shape = SensorShape::Square;
  w.sensor.radius = 3;
  w.sensor.occlusion = false;
  w.connectivity = Connectivity::Four;
  w.mode = ExecutionMode::FollowPath;
  w.start = start;
  return w;
}

namespace {

std::vector<PlannerSpec> paramsPlanners() {
  std::vector<PlannerSpec> planners;
  for (const PaperParamsRow& row : kPaperParamsGamma0) {
    planners.push_back(costUtilityPlanner(row.alpha, row.beta));
  }
  return planners;
}

}  // namespace

ExperimentConfig paramsExperimentConfig(const ParamsExperiment& e) {
  ExperimentConfig config;
  config.name = "paper parameter variation (gamma = 0)";
  config.episodes = e.episodes;
  config.world = paperWorld(e.start);
  config.map_sets.push_back(squareMapSet(e.map_set, e.generator, e.maps, e.base_seed));
  config.planners = paramsPlanners();
  config.source_name = "scout reproduce params";
  config.validate();
  config.source_text = configToToml(config);
  return config;
}

bool ReproductionRow::withinTolerance() const noexcept {
  return std::fabs(muError()) <= kMuTolerance && std::fabs(sigmaError()) <= kSigmaTolerance &&
         failed == 0;
}

std::vector<ReproductionRow> compareWithPaper(const Report& report, const std::string& map_set) {
  std::vector<ReproductionRow> rows;
  for (const PaperParamsRow& paper : kPaperParamsGamma0) {
    ReproductionRow row;
    row.label = weightLabel(paper.alpha, paper.beta);
    row.paper = paper;
    const GroupStats* g = findRow(report, map_set, "50x50", row.label);
    if (g == nullptr) {
      throw Error("the results have no row for planner " + row.label + " on map set " + map_set);
    }
    row.mu = g->mu;
    row.sigma = g->sigma;
    row.mu_se = g->mu_interval.se;
    row.maps = g->maps;
    row.failed = g->failed;
    rows.push_back(row);
  }
  return rows;
}

std::pair<double, double> worstErrors(const std::vector<ReproductionRow>& rows) {
  double mu = 0;
  double sigma = 0;
  for (const ReproductionRow& r : rows) {
    mu = std::max(mu, std::fabs(r.muError()));
    sigma = std::max(sigma, std::fabs(r.sigmaError()));
  }
  return {mu, sigma};
}

std::string reproductionTable(const std::vector<ReproductionRow>& rows) {
  std::ostringstream out;
  out << "| alpha:beta | mu (scout) | mu (paper) | diff | sigma (scout) | sigma (paper) | diff "
         "| SE(mu) | maps | failed | within 5 % / 30 % |\n"
      << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n";
  char line[320];
  for (const ReproductionRow& r : rows) {
    std::snprintf(line, sizeof line,
                  "| %s | %.1f | %.0f | %+.1f %% | %.0f | %.0f | %+.1f %% | %.1f | %zu | %zu | "
                  "%s |\n",
                  r.label.c_str(), r.mu, r.paper.mu, 100 * r.muError(), r.sigma, r.paper.sigma,
                  100 * r.sigmaError(), r.mu_se, r.maps, r.failed,
                  r.withinTolerance() ? "yes" : "NO");
    out << line;
  }
  return out.str();
}

std::vector<CalibrationCandidate> calibrationGrid(const std::vector<double>& density_min,
                                                  const std::vector<double>& density_max,
                                                  const std::vector<int>& max_size) {
  std::vector<CalibrationCandidate> out;
  for (const double lo : density_min) {
    for (const double hi : density_max) {
      if (hi < lo) continue;
      for (const int s : max_size) {
        CalibrationCandidate c;
        char name[64];
        std::snprintf(name, sizeof name, "r%.3g-%.3g-s%d", lo, hi, s);
        c.name = name;
        c.generator.density_min = lo;
        c.generator.density_max = hi;
        c.generator.max_obstacle_size = s;
        c.generator.validate();
        out.push_back(c);
      }
    }
  }
  if (out.empty()) throw ParameterError("calibration grid", "empty", "at least one candidate");
  return out;
}

void Calibration::validate() const {
  if (candidates.empty()) throw ParameterError("calibration candidates", "none", "at least one");
  requireInRange("maps per block", maps, 2, 100000);
  requireInRange("blocks", blocks, 1, 1000);
  requireInRange("episodes", episodes, 1, 100000);
}

std::string calibrationBlockName(const Calibration& calibration, const std::string& candidate,
                                 int block) {
  return calibration.blocks == 1 ? candidate : candidate + ".b" + std::to_string(block);
}

ExperimentConfig calibrationConfig(const Calibration& calibration) {
  calibration.validate();
  ExperimentConfig config;
  config.name = "generator calibration against the paper's parameter variation";
  config.episodes = calibration.episodes;
  config.world = paperWorld(calibration.start);
  for (const CalibrationCandidate& c : calibration.candidates) {
    for (int b = 1; b <= calibration.blocks; ++b) {
      config.map_sets.push_back(
          squareMapSet(calibrationBlockName(calibration, c.name, b), c.generator, calibration.maps,
                       calibration.base_seed + static_cast<std::uint64_t>(b - 1)));
    }
  }
  config.planners = paramsPlanners();
  config.source_name = "scout reproduce calibrate";
  config.validate();
  config.source_text = configToToml(config);
  return config;
}

namespace {

// Per-map mean steps (successful episodes) of every planner of the params
// table, for the maps of one candidate (all blocks) that have all of them.
std::vector<std::array<double, kPaperParamsGamma0.size()>> candidateMaps(
    const std::vector<ResultRow>& rows, const Calibration& calibration,
    const std::string& candidate) {
  std::map<std::string, int> block_of;
  for (int b = 1; b <= calibration.blocks; ++b) {
    block_of[calibrationBlockName(calibration, candidate, b)] = b;
  }
  std::map<std::string, std::size_t> column;
  for (std::size_t i = 0; i < kPaperParamsGamma0.size(); ++i) {
    column[weightLabel(kPaperParamsGamma0[i].alpha, kPaperParamsGamma0[i].beta)] = i;
  }
  // (block, map) -> per planner: sum and count of steps.
  std::map<std::pair<int, int>, std::array<std::pair<double, int>, kPaperParamsGamma0.size()>> sums;
  for (const ResultRow& r : rows) {
    const auto b = block_of.find(r.map_set);
    const auto c = column.find(r.planner);
    if (b == block_of.end() || c == column.end() || !r.success()) continue;
    auto& cell = sums[{b->second, r.map_index}][c->second];
    cell.first += static_cast<double>(r.steps);
    ++cell.second;
  }
  std::vector<std::array<double, kPaperParamsGamma0.size()>> out;
  for (const auto& [key, cells] : sums) {
    std::array<double, kPaperParamsGamma0.size()> means{};
    bool complete = true;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      complete = complete && cells[i].second > 0;
      means[i] = cells[i].second > 0 ? cells[i].first / cells[i].second : 0;
    }
    if (complete) out.push_back(means);
  }
  return out;
}

double passRate(const std::vector<std::array<double, kPaperParamsGamma0.size()>>& maps, int n,
                int draws) {
  if (static_cast<int>(maps.size()) < n || n < 1) return 0;
  Rng rng(kCalibrationSeed);
  std::vector<std::size_t> order(maps.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  int passing = 0;
  for (int d = 0; d < draws; ++d) {
    // A partial Fisher-Yates shuffle draws n maps without replacement.
    for (int i = 0; i < n; ++i) {
      const std::size_t j =
          static_cast<std::size_t>(i) + rng.index(order.size() - static_cast<std::size_t>(i));
      std::swap(order[static_cast<std::size_t>(i)], order[j]);
    }
    bool pass = true;
    for (std::size_t row = 0; row < kPaperParamsGamma0.size() && pass; ++row) {
      std::vector<double> m;
      for (int i = 0; i < n; ++i) m.push_back(maps[order[static_cast<std::size_t>(i)]][row]);
      const PaperMoments moments = paperMoments(m);
      const PaperParamsRow& paper = kPaperParamsGamma0[row];
      pass = std::fabs(moments.mu - paper.mu) <= kMuTolerance * paper.mu &&
             std::fabs(moments.sigma - paper.sigma) <= kSigmaTolerance * paper.sigma;
    }
    passing += pass;
  }
  return static_cast<double>(passing) / draws;
}

}  // namespace

std::vector<CalibrationResult> evaluateCalibration(const Report& report,
                                                   const std::vector<ResultRow>& rows,
                                                   const Calibration& calibration, int draws) {
  std::vector<CalibrationResult> out;
  for (const CalibrationCandidate& c : calibration.candidates) {
    CalibrationResult result;
    result.candidate = c.name;
    std::vector<std::vector<ReproductionRow>> blocks;
    for (int b = 1; b <= calibration.blocks; ++b) {
      blocks.push_back(compareWithPaper(report, calibrationBlockName(calibration, c.name, b)));
      const std::vector<ReproductionRow>& block = blocks.back();
      result.blocks_passing += std::all_of(
          block.begin(), block.end(), [](const ReproductionRow& r) { return r.withinTolerance(); });
    }
    // Pooled over blocks: mu and sigma of all maps, from each block's n, mu
    // and sigma (sigma_b + mu_b^2 is the block's mean of squared map means).
    for (std::size_t row = 0; row < kPaperParamsGamma0.size(); ++row) {
      ReproductionRow pooled = blocks.front()[row];
      double n = 0;
      double sum = 0;
      double sum_squares = 0;
      std::size_t failed = 0;
      for (const auto& block : blocks) {
        const ReproductionRow& r = block[row];
        const double nb = static_cast<double>(r.maps);
        n += nb;
        sum += nb * r.mu;
        sum_squares += nb * (r.sigma + r.mu * r.mu);
        failed += r.failed;
      }
      pooled.maps = static_cast<std::size_t>(n);
      pooled.failed = failed;
      pooled.mu = sum / n;
      pooled.sigma = sum_squares / n - pooled.mu * pooled.mu;
      pooled.mu_se = n > 1 ? std::sqrt(pooled.sigma / (n - 1)) : 0;
      result.pooled.push_back(pooled);
    }
    const auto [mu_error, sigma_error] = worstErrors(result.pooled);
    result.score = std::max(mu_error / kMuTolerance, sigma_error / kSigmaTolerance);
    result.pass_rate = passRate(candidateMaps(rows, calibration, c.name), calibration.maps, draws);
    out.push_back(result);
  }
  return out;
}

}  // namespace scout::experiment
