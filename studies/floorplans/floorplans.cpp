#include "studies/floorplans/floorplans.hpp"

#include <cstdio>
#include <sstream>

#include "scout/core/data_dir.hpp"
#include "scout/core/error.hpp"

namespace scout::experiment {

std::filesystem::path defaultFloorplansConfig() {
  return shippedFile("configs/floorplans.toml").value_or("configs/floorplans.toml");
}

ExperimentConfig floorplansConfig(const std::filesystem::path& toml, const FloorplansDesign& design,
                                  const ModelFiles& models) {
  design.validate();
  ExperimentConfig config = loadExperimentConfig(toml, models);
  if (design.quick) {
    for (MapSetSpec& s : config.map_sets) {
      if (s.files.size() > 3) s.files.resize(3);
      s.episodes = 1;
    }
    config.episodes = 1;
    config.name += " (--quick)";
  }
  config.validate();
  config.source_text = configToToml(config);
  return config;
}

std::string floorplansTable(const Report& report, const ExperimentConfig& config) {
  std::ostringstream out;
  for (const MapSetSpec& set : config.map_sets) {
    if (set.generator) continue;
    out << "| planner | mu [steps] [95 % CI] | S % vs baseline [95 % CI] | Wilcoxon p | plans "
           "| failed | decisions | s / episode |\n"
           "|---|---:|---|---:|---:|---:|---:|---:|\n";
    for (const PlannerSpec& p : config.planners) {
      if (!p.runsOn(set.name)) continue;
      const GroupStats* g = findRow(report, set.name, "files", p.label);
      if (g == nullptr || g->episodes == 0) {
        throw Error("the results have no row for planner " + p.label + " on " + set.name);
      }
      char mu[96];
      if (g->maps >= 2) {
        std::snprintf(mu, sizeof mu, "%.1f [%.1f, %.1f]", g->mu, g->mu_interval.lo,
                      g->mu_interval.hi);
      } else {
        std::snprintf(mu, sizeof mu, "%.1f", g->mu);
      }
      std::string s = "(baseline)";
      std::string wilcoxon = "-";
      if (!g->baseline.empty()) {
        char text[128];
        if (g->pairs >= 2) {
          std::snprintf(text, sizeof text, "%+.2f [%+.2f, %+.2f] vs %s", g->improvement.s,
                        g->improvement.lo, g->improvement.hi, g->baseline.c_str());
          char p_text[32];
          std::snprintf(p_text, sizeof p_text, "%.2g", g->wilcoxon.p);
          wilcoxon = p_text;
        } else {
          std::snprintf(text, sizeof text, "%+.2f vs %s", g->improvement.s, g->baseline.c_str());
        }
        s = text;
      }
      char row[512];
      std::snprintf(row, sizeof row, "| %s | %s | %s | %s | %zu | %zu | %.1f | %.2f |\n",
                    p.label.c_str(), mu, s.c_str(), wilcoxon.c_str(),
                    g->baseline.empty() ? g->maps : g->pairs, g->failed, g->decisions,
                    g->wall_ms / 1000);
      out << row;
    }
    out << "\n";
  }
  return out.str();
}

}  // namespace scout::experiment
