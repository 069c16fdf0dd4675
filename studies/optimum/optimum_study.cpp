#include "studies/optimum/optimum_study.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "scout/core/data_dir.hpp"
#include "scout/core/error.hpp"

namespace scout::experiment {

std::filesystem::path defaultOptimumConfig() {
  return shippedFile("configs/optimum.toml").value_or("configs/optimum.toml");
}

namespace {

int smallestSide(const MapSetSpec& set) {
  int side = 1 << 30;
  for (const MapSize& s : set.sizes) side = std::min(side, std::min(s.width, s.height));
  return side;
}

std::string cell(const MeanInterval& m, std::size_t maps) {
  if (maps == 0 || !std::isfinite(m.mean)) return "-";
  char text[96];
  if (std::isfinite(m.lo) && std::isfinite(m.hi)) {
    std::snprintf(text, sizeof text, "%.3f [%.3f, %.3f]", m.mean, m.lo, m.hi);
  } else {
    std::snprintf(text, sizeof text, "%.3f", m.mean);
  }
  return text;
}

// The group of a map set's one size ("WxH"; generated sets of one size only).
std::string groupOf(const MapSetSpec& set) {
  if (!set.generator) return "files";
  return std::to_string(set.sizes.front().width) + "x" + std::to_string(set.sizes.front().height);
}

}  // namespace

ExperimentConfig optimumStudyConfig(const std::filesystem::path& toml, const OptimumDesign& design,
                                    const ModelFiles& models) {
  design.validate();
  ExperimentConfig config = loadExperimentConfig(toml, models);
  if (!config.optimum.enabled) {
    throw ParseError(toml.string(), 1, "optimum: expected optimum = true in the study's config");
  }
  for (const MapSetSpec& set : config.map_sets) {
    if (!set.generator || set.sizes.size() != 1) {
      throw ParseError(toml.string(), 1,
                       "map set " + set.name + ": expected generated maps of one size");
    }
  }
  if (design.quick) {
    std::map<std::string, std::size_t> smallest;  // generator -> map set index
    for (std::size_t i = 0; i < config.map_sets.size(); ++i) {
      const std::string generator = mapGeneratorName(*config.map_sets[i].generator);
      const auto it = smallest.find(generator);
      if (it == smallest.end() ||
          smallestSide(config.map_sets[i]) < smallestSide(config.map_sets[it->second])) {
        smallest[generator] = i;
      }
    }
    std::set<std::size_t> keep;
    for (const auto& [generator, i] : smallest) keep.insert(i);
    std::vector<MapSetSpec> sets;
    for (std::size_t i = 0; i < config.map_sets.size(); ++i) {
      if (keep.count(i) == 0) continue;
      MapSetSpec set = config.map_sets[i];
      set.sizes = {MapSize{20, 20}};
      set.count = std::min(set.count, 2);
      set.episodes = 1;
      sets.push_back(std::move(set));
    }
    const auto kept = [&](const std::string& name) {
      return std::any_of(sets.begin(), sets.end(),
                         [&](const MapSetSpec& s) { return s.name == name; });
    };
    std::vector<PlannerSpec> planners;
    for (PlannerSpec p : config.planners) {
      if (!p.map_sets.empty()) {
        std::erase_if(p.map_sets, [&](const std::string& name) { return !kept(name); });
        if (p.map_sets.empty()) continue;  // it ran only on sets --quick drops
      }
      planners.push_back(std::move(p));
    }
    config.map_sets = std::move(sets);
    config.planners = std::move(planners);
    config.episodes = 1;
    config.optimum.time_limit_s = 10;
    config.optimum.perturbations = 20;
    config.name += " (--quick)";
  }
  config.validate();
  config.source_text = configToToml(config);
  return config;
}

std::string optimumTable(const Report& report, const ExperimentConfig& config) {
  if (!report.has_optimum) throw Error(report.database + ": the results hold no optima");
  std::ostringstream out;
  std::string header = "| planner |";
  std::string rule = "|---|";
  for (const MapSetSpec& set : config.map_sets) {
    header += " " + set.name + " |";
    rule += "---|";
  }
  const auto table = [&](const char* what, bool lb) {
    out << what << ", mean over maps [95 % CI]:\n\n" << header << "\n" << rule << "\n";
    for (const PlannerSpec& p : config.planners) {
      out << "| " << p.label << " |";
      for (const MapSetSpec& set : config.map_sets) {
        const GroupStats* g =
            p.runsOn(set.name) ? findRow(report, set.name, groupOf(set), p.label) : nullptr;
        out << " "
            << (g == nullptr ? "-"
                             : cell(lb ? g->optimum.to_lb : g->optimum.to_ub, g->optimum.maps))
            << " |";
      }
      out << "\n";
    }
    out << "\n";
  };
  table("steps / UB (a planner takes at least this many times the optimum, up to the UB's slack)",
        false);
  table("steps / LB (at most this many times the optimum)", true);
  out << "The bracket per map set (mean over maps: LB, UB, gap (UB - LB) / UB, maps; limited: "
         "maps where a time limit bound):\n\n"
      << header << "\n"
      << rule << "\n| LB .. UB (gap) |";
  for (const MapSetSpec& set : config.map_sets) {
    const GroupStats* g = findRow(report, set.name, groupOf(set), config.planners.front().label);
    if (g == nullptr || g->optimum.maps == 0) {
      out << " - |";
      continue;
    }
    char text[160];
    std::snprintf(text, sizeof text, " %.1f .. %.1f (%.1f %%), %zu maps%s |", g->optimum.lb,
                  g->optimum.ub, 100 * g->optimum.gap, g->optimum.maps,
                  g->optimum.limited > 0
                      ? (", " + std::to_string(g->optimum.limited) + " limited").c_str()
                      : "");
    out << text;
  }
  out << "\n";
  return out.str();
}

std::string optimumCsv(const Report& report, const ExperimentConfig& config) {
  std::ostringstream out;
  out << "map_set,generator,width,height,planner,maps,steps_over_ub,steps_over_ub_lo,"
         "steps_over_ub_hi,steps_over_lb,steps_over_lb_lo,steps_over_lb_hi,lb,ub,gap\n";
  const auto num = [](double v) {
    if (!std::isfinite(v)) return std::string();
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.6g", v);
    return std::string(buffer);
  };
  for (const MapSetSpec& set : config.map_sets) {
    for (const PlannerSpec& p : config.planners) {
      if (!p.runsOn(set.name)) continue;
      const GroupStats* g = findRow(report, set.name, groupOf(set), p.label);
      if (g == nullptr || g->optimum.maps == 0) continue;
      const OptimumRatios& o = g->optimum;
      out << set.name << ',' << mapGeneratorName(*set.generator) << ',' << set.sizes.front().width
          << ',' << set.sizes.front().height << ',' << p.label << ',' << o.maps << ','
          << num(o.to_ub.mean) << ',' << num(o.to_ub.lo) << ',' << num(o.to_ub.hi) << ','
          << num(o.to_lb.mean) << ',' << num(o.to_lb.lo) << ',' << num(o.to_lb.hi) << ','
          << num(o.lb) << ',' << num(o.ub) << ',' << num(o.gap) << '\n';
    }
  }
  return out.str();
}

}  // namespace scout::experiment
