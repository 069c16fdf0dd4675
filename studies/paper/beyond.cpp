#include "studies/paper/beyond.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "scout/core/data_dir.hpp"
#include "scout/core/error.hpp"
#include "scout/experiment/learn_model_files.hpp"
#include "studies/paper/published.hpp"

namespace scout::paper {

using namespace experiment;

namespace {

constexpr const char* kBaseline = "cu-1:15";
const std::vector<std::string> kFamilies{"rect", "rooms", "maze"};

bool startsWith(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

std::string sideGroup(int side) { return std::to_string(side) + "x" + std::to_string(side); }

std::string lookaheadSet(const std::string& family, int side) {
  return family + "-la-" + std::to_string(side);
}

// "S [lo, hi], p (n maps)" of a row against its baseline, or "-".
std::string comparison(const GroupStats* g) {
  if (g == nullptr || g->pairs == 0) return "-";
  char text[160];
  if (g->pairs < 2) {
    std::snprintf(text, sizeof text, "%+.2f (1 map)", g->improvement.s);
  } else {
    std::snprintf(text, sizeof text, "%+.2f [%+.2f, %+.2f], p %.2g (%zu)", g->improvement.s,
                  g->improvement.lo, g->improvement.hi, g->wilcoxon.p, g->pairs);
  }
  return text;
}

// The first row of a planner whose label starts with `prefix` on a set/group.
const GroupStats* findByPrefix(const Report& report, const std::string& set,
                               const std::string& group, const std::string& prefix,
                               std::string* label = nullptr) {
  for (const GroupStats& g : report.rows) {
    if (g.map_set == set && g.map_group == group && startsWith(g.planner, prefix) &&
        g.episodes > 0) {
      if (label != nullptr) *label = g.planner;
      return &g;
    }
  }
  return nullptr;
}

const MapSetSpec* findSet(const ExperimentConfig& config, const std::string& name) {
  for (const MapSetSpec& s : config.map_sets) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

const GroupStats& requireRow(const Report& report, const std::string& set, const std::string& group,
                             const std::string& planner) {
  const GroupStats* g = findRow(report, set, group, planner);
  if (g == nullptr || g->episodes == 0) {
    throw Error("the results have no row for planner " + planner + " on " + set + "/" + group);
  }
  return *g;
}

// "bound-h300" -> "H = 300".
std::string boundName(const std::string& label) {
  return "H = " + label.substr(std::string("bound-h").size());
}

// With `quick`, 1 map per set and 1 episode; then the checks, and the TOML
// that the results database records.
ExperimentConfig finishDesign(ExperimentConfig config, bool quick) {
  if (quick) {
    for (MapSetSpec& s : config.map_sets) {
      s.count = 1;
      s.episodes = 1;
    }
    config.episodes = 1;
    config.name += " (--quick)";
  }
  config.validate();
  config.source_text = configToToml(config);
  return config;
}

}  // namespace

std::filesystem::path defaultBeyondConfig() {
  return shippedFile("configs/beyond.toml").value_or("configs/beyond.toml");
}

ExperimentConfig beyondConfig(const std::filesystem::path& toml, const BeyondDesign& design) {
  ExperimentConfig config = loadExperimentConfig(toml, learnModelFiles());
  if (design.bound_only) {
    std::vector<MapSetSpec> sets;
    for (const MapSetSpec& s : config.map_sets) {
      if (startsWith(s.name, "rect-la-")) sets.push_back(s);
    }
    std::vector<PlannerSpec> planners;
    for (PlannerSpec p : config.planners) {
      if (p.label != kBaseline && !startsWith(p.label, "bound")) continue;
      std::vector<std::string> kept;
      for (const std::string& name : p.map_sets) {
        if (startsWith(name, "rect-la-")) kept.push_back(name);
      }
      if (!p.map_sets.empty() && kept.empty()) continue;
      p.map_sets = kept;
      planners.push_back(p);
    }
    config.map_sets = sets;
    config.planners = planners;
    config.name += " (bound only)";
  }
  if (design.quick) {
    for (PlannerSpec& p : config.planners) {
      if (!p.config.isLookahead()) continue;
      p.config.lookahead.horizon = 30;
      p.config.lookahead.samples = 1;
    }
  }
  return finishDesign(config, design.quick);
}

std::string beyondTables(const Report& report, const Report& against_nearest,
                         const ExperimentConfig& config) {
  std::ostringstream out;
  for (const std::string& family : kFamilies) {
    const MapSetSpec* set = findSet(config, family);
    if (set == nullptr) continue;
    out << "**" << family << "** (" << (set->generator ? mapGeneratorName(*set->generator) : "")
        << " maps)\n\n"
        << "| L | mu cu-1:15 | bound | rollout | learned | paper 1:12:1:20 | paper (published) "
           "| learned vs nearest |\n|---:|---:|---|---|---|---|---:|---|\n";
    for (const MapSize size : set->sizes) {
      const std::string group = sideGroup(size.width);
      const GroupStats& base = requireRow(report, family, group, kBaseline);
      const std::string la = lookaheadSet(family, size.width);
      std::string bound_label;
      const GroupStats* bound = findByPrefix(report, la, group, "bound", &bound_label);
      const GroupStats* rollout = findByPrefix(report, la, group, "rollout");
      char mu[32];
      std::snprintf(mu, sizeof mu, "%.1f", base.mu);
      const double published = family == "rect" ? paperPublishedS(size.width) : kNoValue;
      char paper[32] = "-";
      if (!std::isnan(published)) std::snprintf(paper, sizeof paper, "%+.1f", published);
      std::string bound_cell = comparison(bound);
      if (bound != nullptr && bound_label != "bound") bound_cell += ", " + boundName(bound_label);
      out << "| " << size.width << " | " << mu << " | " << bound_cell << " | "
          << comparison(rollout) << " | "
          << comparison(&requireRow(report, family, group, "learned")) << " | "
          << comparison(findRow(report, family, group, "paper-1:12:1:20")) << " | " << paper
          << " | " << comparison(findRow(against_nearest, family, group, "learned")) << " |\n";
    }
    out << "\n";
  }
  return out.str();
}

PlotOptions beyondPlotOptions() {
  PlotOptions plots;
  std::string published = "rect:";
  for (const PaperMapSizePoint& p : kPaperMapSizes) {
    published += (published.back() == ':' ? "" : ",") + std::to_string(p.side) + "=" +
                 std::to_string(p.s_h3_h4);
  }
  plots.extra_args = {"--panels", "--published", published};
  return plots;
}

std::string boundTable(const Report& report, const ExperimentConfig& config) {
  std::ostringstream out;
  out << "| L | maps | horizon | mu cu-1:15 | mu bound | S % [95 % CI] | Wilcoxon p |\n"
         "|---:|---:|---|---:|---:|---|---:|\n";
  for (const MapSetSpec& set : config.map_sets) {
    if (!startsWith(set.name, "rect-la-")) continue;
    for (const MapSize size : set.sizes) {
      const std::string group = sideGroup(size.width);
      std::string label;
      const GroupStats* bound = findByPrefix(report, set.name, group, "bound", &label);
      if (bound == nullptr) throw Error("the results have no bound row on " + set.name);
      const GroupStats& base = requireRow(report, set.name, group, kBaseline);
      const int planner = config.plannerIndex(label);
      const int horizon =
          planner < 0 ? 0
                      : config.planners[static_cast<std::size_t>(planner)].config.lookahead.horizon;
      char row[256];
      std::snprintf(
          row, sizeof row, "| %d | %zu | %s | %.1f | %.1f | %+.2f [%+.2f, %+.2f] | %.2g |\n",
          size.width, bound->pairs,
          horizon == 0 ? "to full coverage" : (std::to_string(horizon) + " steps").c_str(), base.mu,
          bound->mu, bound->improvement.s, bound->improvement.lo, bound->improvement.hi,
          bound->wilcoxon.p);
      out << row;
    }
  }
  return out.str();
}

std::filesystem::path defaultRoomsConfirmationConfig() {
  return shippedFile("configs/beyond_rooms_confirmation.toml")
      .value_or("configs/beyond_rooms_confirmation.toml");
}

ExperimentConfig roomsConfirmationConfig(const std::filesystem::path& toml,
                                         const BeyondDesign& design) {
  if (design.bound_only) {
    throw ParameterError("bound_only", "true", "false: the confirmatory run has no bound");
  }
  return finishDesign(loadExperimentConfig(toml, learnModelFiles()), design.quick);
}

std::string roomsConfirmationTable(const Report& report, const Report& against_nearest,
                                   const ExperimentConfig& config) {
  std::ostringstream out;
  out << "| map set | L | planner | maps | mu | S vs cu-1:15 | S vs nearest |\n"
         "|---|---:|---|---:|---:|---|---|\n";
  for (const MapSetSpec& set : config.map_sets) {
    for (const MapSize size : set.sizes) {
      const std::string group = sideGroup(size.width);
      for (const PlannerSpec& p : config.planners) {
        const GroupStats& g = requireRow(report, set.name, group, p.label);
        char head[192];
        std::snprintf(head, sizeof head, "| %s | %d | %s | %zu | %.1f | ", set.name.c_str(),
                      size.width, p.label.c_str(), g.maps, g.mu);
        out << head << (p.label == kBaseline ? "(baseline)" : comparison(&g)) << " | "
            << (p.label == "nearest"
                    ? "(baseline)"
                    : comparison(findRow(against_nearest, set.name, group, p.label)))
            << " |\n";
      }
    }
  }
  return out.str();
}

}  // namespace scout::paper
