#include "studies/paper/calibration.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>

#include "scout/core/error.hpp"
#include "scout/core/random.hpp"
#include "scout/experiment/statistics.hpp"

namespace scout::paper {

using experiment::ExperimentConfig;
using experiment::MapSetSpec;
using experiment::paperMoments;
using experiment::PaperMoments;
using experiment::Report;
using experiment::ResultRow;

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

ExperimentConfig calibrationConfig(const Calibration& calibration, const ExperimentConfig& params) {
  calibration.validate();
  if (params.map_sets.size() != 1) {
    throw ParameterError("calibration design", std::to_string(params.map_sets.size()) + " map sets",
                         "the params design (one map set)");
  }
  ExperimentConfig config = params;
  config.name = "generator calibration against the paper's parameter variation";
  config.episodes = calibration.episodes;
  config.world.start = calibration.start;
  config.map_sets.clear();
  const MapSetSpec& design = params.map_sets.front();
  for (const CalibrationCandidate& c : calibration.candidates) {
    for (int b = 1; b <= calibration.blocks; ++b) {
      MapSetSpec set = design;
      set.name = calibrationBlockName(calibration, c.name, b);
      RandomRectanglesParams generator = c.generator;
      generator.width = generator.height = design.sizes.front().width;
      set.generator.emplace(std::in_place_type<RandomRectanglesParams>, generator);
      set.count = calibration.maps;
      set.base_seed = calibration.base_seed + static_cast<std::uint64_t>(b - 1);
      config.map_sets.push_back(set);
    }
  }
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

}  // namespace scout::paper
