#include "scout/experiment/learned.hpp"

#include <cstdio>
#include <sstream>

#include "scout/core/error.hpp"

namespace scout::experiment {

namespace {

// The paper planner with H3 from `model` (checked and hashed here, so a
// config never holds a model nobody looked at).
PlannerSpec h3Planner(const std::string& label, double alpha, double beta, double gamma,
                      double delta, const std::filesystem::path& model) {
  PlannerSpec p;
  p.label = label;
  p.config = defaultPlannerConfig("paper");
  p.config.frontier.evaluator.weights = {alpha, beta, gamma, delta};
  p.config.frontier.sampling = {15, 12};
  p.model.path = model.lexically_normal();
  checkModel(p);
  return p;
}

ExperimentConfig squareConfig(const std::string& name, const ParamsExperiment& maps,
                              std::vector<PlannerSpec> planners) {
  ExperimentConfig config;
  config.name = name;
  config.episodes = maps.episodes;
  config.world = paperWorld(maps.start);
  config.map_sets.push_back(squareMapSet(maps.map_set, maps.generator, maps.maps, maps.base_seed));
  config.planners = std::move(planners);
  config.source_name = "scout reproduce";
  config.validate();
  config.source_text = configToToml(config);
  return config;
}

ExperimentConfig sweepConfig(const std::string& name, const std::string& prefix,
                             const ParamsExperiment& maps, const std::vector<SweepModel>& models) {
  std::vector<PlannerSpec> planners{costUtilityPlanner(1, 12)};
  for (const SweepModel& m : models) {
    planners.push_back(h3Planner(prefix + std::to_string(m.value), 1, 12, 1, 0, m.path));
    planners.back().baseline = planners.front().label;
  }
  return squareConfig(name, maps, std::move(planners));
}

std::string number(const char* format, double v) {
  if (std::isnan(v)) return "-";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, v);
  return buffer;
}

std::string relative(double ours, double paper) {
  if (std::isnan(ours) || std::isnan(paper) || paper == 0) return "-";
  return number("%+.1f %%", 100 * (ours - paper) / paper);
}

}  // namespace

ExperimentConfig gammaOneConfig(const ParamsExperiment& maps, const std::filesystem::path& model) {
  std::vector<PlannerSpec> planners;
  for (const PaperParamsRow& row : kPaperParamsGamma1) {
    planners.push_back(costUtilityPlanner(row.alpha, row.beta));
    planners.push_back(
        h3Planner(weightLabel(row.alpha, row.beta) + ":1", row.alpha, row.beta, 1, 0, model));
    planners.back().baseline = weightLabel(row.alpha, row.beta);
  }
  return squareConfig("paper parameter variation, gamma = 1", maps, std::move(planners));
}

ExperimentConfig stateSizeConfig(const ParamsExperiment& maps,
                                 const std::vector<SweepModel>& models) {
  return sweepConfig("paper state size d (1:12:1, T = 1)", "d", maps, models);
}

ExperimentConfig horizonConfig(const ParamsExperiment& maps,
                               const std::vector<SweepModel>& models) {
  return sweepConfig("paper look-ahead T (1:12:1, d = 40)", "T", maps, models);
}

ExperimentConfig deltaConfig(const ParamsExperiment& maps, const std::filesystem::path& model) {
  std::vector<PlannerSpec> planners{costUtilityPlanner(1, 12)};
  planners.push_back(h3Planner("1:12:1", 1, 12, 1, 0, model));
  planners.back().baseline = "1:12";
  for (const PaperSweepPoint& p : kPaperDeltas) {
    planners.push_back(h3Planner("delta" + std::to_string(p.value), 1, 12, 1, p.value, model));
    planners.back().baseline = "1:12";
  }
  return squareConfig("paper H4 weight delta (1:12:1:delta, d = 40, T = 1)", maps,
                      std::move(planners));
}

ExperimentConfig mapSizesConfig(const MapSizesExperiment& e, const std::filesystem::path& model) {
  ExperimentConfig config;
  config.name = "paper map sizes (H3, H3 + H4)";
  config.episodes = e.episodes;
  config.world = paperWorld(e.start);
  MapSetSpec set;
  set.name = e.map_set;
  set.generator.emplace(std::in_place_type<RandomRectanglesParams>, e.generator);
  for (const int side : e.sides) set.sizes.push_back({side, side});
  set.count = e.maps;
  set.base_seed = e.base_seed;
  config.map_sets.push_back(set);
  PlannerSpec baseline = costUtilityPlanner(1, 15);
  baseline.label = "baseline-1:15";
  config.planners.push_back(baseline);
  config.planners.push_back(h3Planner("h3-1:12:1", 1, 12, 1, 0, model));
  config.planners.push_back(h3Planner("h3h4-1:12:1:20", 1, 12, 1, 20, model));
  config.planners[1].baseline = config.planners[2].baseline = baseline.label;
  config.source_name = "scout reproduce";
  config.validate();
  config.source_text = configToToml(config);
  return config;
}

std::string learnedTable(const Report& report, const std::string& map_set,
                         const std::vector<LearnedRow>& rows) {
  bool sigma = false;
  bool mse = false;
  for (const LearnedRow& r : rows) {
    sigma = sigma || !std::isnan(r.paper_sigma);
    mse = mse || !std::isnan(r.mse) || !std::isnan(r.paper_mse);
  }
  std::ostringstream out;
  out << "| setting | planner | mu (scout) | mu (paper) | diff | SE(mu) |";
  if (sigma) out << " sigma (scout) | sigma (paper) | diff |";
  out << " S % (scout) [95 % CI] | S % (paper) |";
  if (mse) out << " val MSE (scout) | val MSE (paper) |";
  out << " maps | failed |\n|---|---|---:|---:|---:|---:|";
  if (sigma) out << "---:|---:|---:|";
  out << "---:|---:|";
  if (mse) out << "---:|---:|";
  out << "---:|---:|\n";
  for (const LearnedRow& r : rows) {
    const GroupStats* g = findRow(report, map_set, r.group, r.planner);
    if (g == nullptr) {
      throw Error("the results have no row for planner " + r.planner + " on " + map_set + "/" +
                  r.group);
    }
    out << "| " << r.setting << " | " << r.planner << " | " << number("%.1f", g->mu) << " | "
        << number("%.0f", r.paper_mu) << " | " << relative(g->mu, r.paper_mu) << " | "
        << number("%.1f", g->mu_interval.se) << " |";
    if (sigma) {
      out << " " << number("%.0f", g->sigma) << " | " << number("%.0f", r.paper_sigma) << " | "
          << relative(g->sigma, r.paper_sigma) << " |";
    }
    if (g->baseline.empty() || g->pairs == 0) {
      out << " - |";
    } else {
      char s[96];
      std::snprintf(s, sizeof s, " %+.2f [%+.2f, %+.2f] |", g->improvement.s, g->improvement.lo,
                    g->improvement.hi);
      out << s;
    }
    out << " " << number("%+.1f", r.paper_s) << " |";
    if (mse) out << " " << number("%.4g", r.mse) << " | " << number("%.4g", r.paper_mse) << " |";
    out << " " << g->maps << " | " << g->failed << (g->failed > 0 ? " (!)" : "") << " |\n";
  }
  return out.str();
}

}  // namespace scout::experiment
