#include "scout/experiment/report.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "report_replays.hpp"
#include "scout/core/data_dir.hpp"
#include "scout/core/error.hpp"
#include "scout/io/atomic_file.hpp"

extern char** environ;

namespace scout::experiment {

const char* toString(ReportMetric metric) noexcept {
  return metric == ReportMetric::Travel ? "travel" : "steps";
}

ReportMetric parseReportMetric(const std::string& text, const std::string& parameter) {
  if (text == "steps") return ReportMetric::Steps;
  if (text == "travel") return ReportMetric::Travel;
  throw ParameterError(parameter, "'" + text + "'", "steps or travel");
}

void ReportOptions::validate() const {
  if (!(level > 0 && level < 1)) {
    throw ParameterError("confidence level", std::to_string(level), "a value in (0, 1)");
  }
}

namespace {

constexpr std::size_t kBandPoints = 200;

// Job keys are SET/GROUP/MAP/PLANNER/EPISODE and no part contains '/'.
std::vector<std::string> splitKey(const std::string& key) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(key);
  while (std::getline(in, part, '/')) parts.push_back(part);
  return parts;
}

double meanOf(const std::vector<double>& v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  double sum = 0;
  for (const double x : v) sum += x;
  return sum / static_cast<double>(v.size());
}

struct MapData {
  std::vector<double> steps;  // successful episodes
  std::array<std::vector<double>, 3> steps_to;
  // Successful episodes with an optimum: steps / UB, steps / LB, and the
  // optimum's LB, UB, gap and whether a time limit bound.
  std::vector<double> to_ub;
  std::vector<double> to_lb;
  std::vector<double> lb;
  std::vector<double> ub;
  std::vector<double> gap;
  bool limited = false;
};

struct GroupData {
  std::size_t planned = 0;
  std::size_t episodes = 0;
  std::size_t failed = 0;
  std::map<std::string, std::size_t> failed_by_status;
  double decisions = 0;
  double wall_ms = 0;
  std::set<int> sizes_w;
  std::set<int> sizes_h;
  std::map<int, MapData> maps;
  std::vector<const ResultRow*> rows;
};

using GroupKey = std::tuple<std::string, std::string, std::string>;  // set, group, planner

// Per-map means of the maps with at least one successful episode.
std::map<int, double> perMapMeans(const GroupData& c) {
  std::map<int, double> out;
  for (const auto& [index, data] : c.maps) {
    if (!data.steps.empty()) out[index] = meanOf(data.steps);
  }
  return out;
}

CoverageBand makeBand(const GroupKey& key, const GroupData& c) {
  CoverageBand band;
  std::tie(band.map_set, band.map_group, band.planner) = key;
  std::int64_t longest = 0;
  for (const ResultRow* r : c.rows) {
    longest = std::max<std::int64_t>(longest, static_cast<std::int64_t>(r->covered.size()) - 1);
  }
  const std::size_t points =
      std::min<std::size_t>(kBandPoints, static_cast<std::size_t>(longest) + 1);
  std::vector<double> values(c.rows.size());
  for (std::size_t i = 0; i < points; ++i) {
    const std::int64_t step =
        points == 1 ? 0
                    : static_cast<std::int64_t>(
                          std::llround(static_cast<double>(i) * static_cast<double>(longest) /
                                       static_cast<double>(points - 1)));
    for (std::size_t e = 0; e < c.rows.size(); ++e) {
      const ResultRow& r = *c.rows[e];
      if (r.covered.empty() || r.coverable == 0) {
        values[e] = 100;
        continue;
      }
      const std::size_t at =
          std::min<std::size_t>(static_cast<std::size_t>(step), r.covered.size() - 1);
      values[e] = 100.0 * r.covered[at] / static_cast<double>(r.coverable);
    }
    std::vector<double> sorted = values;
    std::sort(sorted.begin(), sorted.end());
    band.steps.push_back(step);
    band.mean.push_back(meanOf(values));
    band.p10.push_back(quantileSorted(sorted, 0.10));
    band.p90.push_back(quantileSorted(sorted, 0.90));
  }
  return band;
}

}  // namespace

Report buildReport(const ResultStore& store, const ReportOptions& options) {
  options.validate();
  store.requireInitialized();
  const StoreMeta meta = store.storeMeta();
  Report report;
  report.database = store.path().string();
  report.config_name = meta.config_name;
  report.fingerprint = store.fingerprint();
  report.level = options.level;
  report.metric = options.metric;

  std::map<GroupKey, GroupData> cells;
  const std::map<std::string, std::string> jobs = store.jobs();
  report.jobs = jobs.size();
  for (const auto& [key, params] : jobs) {
    const std::vector<std::string> parts = splitKey(key);
    if (parts.size() != 5) throw Error(report.database + ": malformed job key " + key);
    ++cells[{parts[0], parts[1], parts[3]}].planned;
  }
  // The optimum cache under the settings the experiment ran with.
  std::map<std::tuple<std::string, std::string, int, int, int>, OptimumRow> optima;
  if (const auto settings = store.meta("optimum")) {
    std::string hash;
    try {
      hash = nlohmann::json::parse(*settings).at("params_hash").get<std::string>();
    } catch (const nlohmann::json::exception& e) {
      throw Error(report.database + ": corrupt meta value optimum: " + e.what());
    }
    for (MapOptimum& m : store.mapOptima(hash)) {
      const Cell start = m.optimum.start;
      optima.emplace(std::make_tuple(m.map_set, m.map_group, m.map_index, start.x, start.y),
                     std::move(m.optimum));
    }
  }
  const std::vector<ResultRow> results = store.results();
  report.results = results.size();
  for (const ResultRow& r : results) {
    GroupData& c = cells[{r.map_set, r.map_group, r.planner}];
    ++c.episodes;
    c.rows.push_back(&r);
    c.sizes_w.insert(r.width);
    c.sizes_h.insert(r.height);
    c.decisions += static_cast<double>(r.decisions);
    c.wall_ms += 1e3 * r.wall_time_s;
    MapData& m = c.maps[r.map_index];
    if (!r.success()) {
      ++c.failed;
      ++c.failed_by_status[toString(r.status)];
      continue;
    }
    if (options.metric == ReportMetric::Travel && std::isnan(r.travel)) {
      throw Error(report.database + ": job " + r.job_key +
                  " has no travel distance (a database made before schema version 3, with "
                  "8-connected motion); report it by steps");
    }
    m.steps.push_back(options.metric == ReportMetric::Travel ? r.travel
                                                             : static_cast<double>(r.steps));
    for (std::size_t k = 0; k < 3; ++k) {
      if (r.steps_to[k] >= 0) m.steps_to[k].push_back(static_cast<double>(r.steps_to[k]));
    }
    const auto opt =
        optima.find(std::make_tuple(r.map_set, r.map_group, r.map_index, r.start.x, r.start.y));
    if (opt != optima.end() && opt->second.feasible && opt->second.ub > 0) {
      const OptimumRow& o = opt->second;
      const auto steps = static_cast<double>(r.steps);
      m.to_ub.push_back(steps / static_cast<double>(o.ub));
      if (o.lb > 0) m.to_lb.push_back(steps / static_cast<double>(o.lb));
      m.lb.push_back(static_cast<double>(o.lb));
      m.ub.push_back(static_cast<double>(o.ub));
      m.gap.push_back(static_cast<double>(o.ub - o.lb) / static_cast<double>(o.ub));
      m.limited = m.limited || o.limited;
    }
  }

  // Order: map sets and planners as in the config, groups by size.
  const auto rank = [](const std::vector<std::string>& order, const std::string& name) {
    const auto it = std::find(order.begin(), order.end(), name);
    return it == order.end() ? order.size() : static_cast<std::size_t>(it - order.begin());
  };
  std::vector<GroupKey> keys;
  for (const auto& [key, c] : cells) keys.push_back(key);
  const auto groupArea = [&](const GroupKey& k) {
    const GroupData& c = cells.at(k);
    return c.sizes_w.empty() ? 0L : static_cast<long>(*c.sizes_w.begin()) * *c.sizes_h.begin();
  };
  std::stable_sort(keys.begin(), keys.end(), [&](const GroupKey& a, const GroupKey& b) {
    const auto ra =
        std::make_tuple(rank(meta.map_sets, std::get<0>(a)), groupArea(a), std::get<1>(a),
                        rank(meta.planners, std::get<2>(a)), std::get<2>(a));
    const auto rb =
        std::make_tuple(rank(meta.map_sets, std::get<0>(b)), groupArea(b), std::get<1>(b),
                        rank(meta.planners, std::get<2>(b)), std::get<2>(b));
    return ra < rb;
  });

  for (const GroupKey& key : keys) {
    const GroupData& c = cells.at(key);
    GroupStats g;
    std::tie(g.map_set, g.map_group, g.planner) = key;
    if (c.sizes_w.size() == 1 && c.sizes_h.size() == 1) {
      g.width = *c.sizes_w.begin();
      g.height = *c.sizes_h.begin();
    }
    g.planned = c.planned;
    g.episodes = c.episodes;
    pickReplayJobs(g, c.rows);
    g.failed = c.failed;
    g.failed_by_status = c.failed_by_status;
    if (c.episodes > 0) {
      g.decisions = c.decisions / static_cast<double>(c.episodes);
      g.wall_ms = c.wall_ms / static_cast<double>(c.episodes);
    }
    const std::map<int, double> means = perMapMeans(c);
    std::vector<double> m;
    for (const auto& [index, v] : means) m.push_back(v);
    g.maps = m.size();
    const PaperMoments moments = paperMoments(m);
    g.mu = moments.mu;
    g.sigma = moments.sigma;
    g.mu_interval = meanInterval(m, options.level);
    for (std::size_t k = 0; k < 3; ++k) {
      std::vector<double> per_map;
      for (const auto& [index, data] : c.maps) {
        if (!data.steps_to[k].empty()) per_map.push_back(meanOf(data.steps_to[k]));
      }
      g.steps_to[k] = meanOf(per_map);
    }
    std::vector<double> to_ub;
    std::vector<double> to_lb;
    std::vector<double> lb;
    std::vector<double> ub;
    std::vector<double> gap;
    for (const auto& [index, data] : c.maps) {
      if (data.to_ub.empty()) continue;
      to_ub.push_back(meanOf(data.to_ub));
      if (!data.to_lb.empty()) to_lb.push_back(meanOf(data.to_lb));
      lb.push_back(meanOf(data.lb));
      ub.push_back(meanOf(data.ub));
      gap.push_back(meanOf(data.gap));
      g.optimum.limited += data.limited ? 1 : 0;
    }
    g.optimum.maps = to_ub.size();
    if (g.optimum.maps > 0) {
      report.has_optimum = true;
      g.optimum.to_ub = meanInterval(to_ub, options.level);
      g.optimum.to_lb = meanInterval(to_lb, options.level);
      g.optimum.lb = meanOf(lb);
      g.optimum.ub = meanOf(ub);
      g.optimum.gap = meanOf(gap);
    }
    report.rows.push_back(std::move(g));
    if (!c.rows.empty()) report.bands.push_back(makeBand(key, c));
  }

  // Comparisons, paired by map index within the group.
  for (GroupStats& g : report.rows) {
    std::string baseline = options.baseline;
    if (baseline.empty()) {
      const auto it = meta.baselines.find(g.planner);
      if (it != meta.baselines.end()) baseline = it->second;
    }
    if (baseline.empty() || baseline == g.planner) continue;
    const auto it = cells.find({g.map_set, g.map_group, baseline});
    if (it == cells.end()) continue;
    g.baseline = baseline;
    const std::map<int, double> mb = perMapMeans(it->second);
    const std::map<int, double> mv = perMapMeans(cells.at({g.map_set, g.map_group, g.planner}));
    std::vector<double> b;
    std::vector<double> v;
    std::vector<double> d;
    for (const auto& [index, value] : mv) {
      const auto found = mb.find(index);
      if (found == mb.end()) continue;
      b.push_back(found->second);
      v.push_back(value);
      d.push_back(found->second - value);
    }
    g.pairs = b.size();
    g.improvement = pairedImprovement(b, v, options.level);
    g.difference = meanInterval(d, options.level);
    g.wilcoxon = wilcoxonSignedRank(d);
  }
  return report;
}

const GroupStats* findRow(const Report& report, const std::string& map_set,
                          const std::string& map_group, const std::string& planner) {
  for (const GroupStats& g : report.rows) {
    if (g.map_set == map_set && g.map_group == map_group && g.planner == planner) return &g;
  }
  return nullptr;
}

namespace {

std::string fixed(double v, int digits) {
  if (!std::isfinite(v)) return "-";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, v);
  return buffer;
}

std::string pValue(double p) {
  if (!std::isfinite(p)) return "-";
  char buffer[32];
  if (p < 1e-4) {
    std::snprintf(buffer, sizeof buffer, "%.1e", p);
  } else {
    std::snprintf(buffer, sizeof buffer, "%.4f", p);
  }
  return buffer;
}

std::string interval(double lo, double hi, int digits) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) return "-";
  return "[" + fixed(lo, digits) + ", " + fixed(hi, digits) + "]";
}

using Json = nlohmann::ordered_json;

Json number(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

}  // namespace

std::string reportMarkdown(const Report& r) {
  std::ostringstream out;
  const std::string level = fixed(100 * r.level, 0) + " %";
  out << "# Experiment report" << (r.config_name.empty() ? "" : ": " + r.config_name) << "\n\n"
      << "Database `" << r.database << "`, job list " << r.fingerprint << ": " << r.results
      << " of " << r.jobs << " jobs finished.\n\n"
      << "| map set | size | planner | maps | episodes | failed | mu | sigma | SE(mu) | " << level
      << " CI of mu | to 90 % | to 95 % | to 99 % | baseline | S % | " << level
      << " CI of S | Wilcoxon p |\n"
      << "|---|---|---|---:|---:|---:|---:|---:|---:|---|---:|---:|---:|---|---:|---|---:|\n";
  bool flagged_failed = false;
  std::map<std::string, std::size_t> failed_by_status;  // over every row
  bool flagged_incomplete = false;
  for (const GroupStats& g : r.rows) {
    std::string episodes = std::to_string(g.episodes);
    if (g.episodes < g.planned) {
      episodes += " of " + std::to_string(g.planned) + " (!)";
      flagged_incomplete = true;
    }
    std::string failed = std::to_string(g.failed);
    if (g.failed > 0) {
      failed += " (!)";
      flagged_failed = true;
      for (const auto& [status, n] : g.failed_by_status) failed_by_status[status] += n;
    }
    out << "| " << g.map_set << " | " << g.map_group << " | " << g.planner << " | " << g.maps
        << " | " << episodes << " | " << failed << " | " << fixed(g.mu, 1) << " | "
        << fixed(g.sigma, 0) << " | " << fixed(g.mu_interval.se, 1) << " | "
        << interval(g.mu_interval.lo, g.mu_interval.hi, 1) << " | " << fixed(g.steps_to[0], 1)
        << " | " << fixed(g.steps_to[1], 1) << " | " << fixed(g.steps_to[2], 1) << " | ";
    if (g.baseline.empty()) {
      out << "- | - | - | - |\n";
    } else {
      out << g.baseline << " (" << g.pairs << " maps) | " << fixed(g.improvement.s, 2) << " | "
          << interval(g.improvement.lo, g.improvement.hi, 2) << " | " << pValue(g.wilcoxon.p)
          << " |\n";
    }
  }
  const bool travel = r.metric == ReportMetric::Travel;
  out << "\nmu: mean over maps of the per-map mean "
      << (travel ? "travel distance (cells: 1 per straight step, sqrt(2) per diagonal one)"
                 : "steps")
      << "; sigma: mean over maps of (per-map mean)^2 minus mu^2 (the paper's \"variance\", "
      << (travel ? "cells^2" : "steps^2")
      << "); SE and the t interval of mu "
         "are over maps. S = (mu_baseline - mu) / mu_baseline * 100 on the maps both planners "
         "share, with a delta-method t interval from the paired per-map means; Wilcoxon: "
         "two-sided signed-rank test of the per-map differences (exact for up to 50 maps). "
         "Steps to 90 / 95 / 99 %: mean over maps of the per-map mean first step reaching that "
         "coverage of C.\n";
  if (flagged_failed) {
    out << "\n(!) failed: episodes that hit the step cap or found no reachable frontier; they "
           "are left out of every mean above, and a map with no successful episode is left out "
           "of mu.";
    std::string kinds;
    for (const auto& [status, n] : failed_by_status) {
      kinds += (kinds.empty() ? "" : ", ") + status + " " + std::to_string(n);
    }
    out << " By kind: " << kinds << ".\n";
  }
  if (flagged_incomplete) {
    out << "\n(!) episodes: not every planned job has a result yet (run the experiment again "
           "to finish it).\n";
  }
  if (r.has_optimum) {
    out << "\n## How far from optimal\n\n"
        << "| map set | size | planner | maps | LB | UB | gap % | steps / UB | " << level
        << " CI | steps / LB | " << level << " CI |\n"
        << "|---|---|---|---:|---:|---:|---:|---:|---|---:|---|\n";
    bool limited = false;
    for (const GroupStats& g : r.rows) {
      if (g.optimum.maps == 0) continue;
      const OptimumRatios& o = g.optimum;
      std::string maps = std::to_string(o.maps);
      if (o.limited > 0) {
        maps += " (" + std::to_string(o.limited) + " limited)";
        limited = true;
      }
      out << "| " << g.map_set << " | " << g.map_group << " | " << g.planner << " | " << maps
          << " | " << fixed(o.lb, 1) << " | " << fixed(o.ub, 1) << " | " << fixed(100 * o.gap, 1)
          << " | " << fixed(o.to_ub.mean, 3) << " | " << interval(o.to_ub.lo, o.to_ub.hi, 3)
          << " | " << fixed(o.to_lb.mean, 3) << " | " << interval(o.to_lb.lo, o.to_lb.hi, 3)
          << " |\n";
    }
    out << "\nThe offline optimum OPT of each map and start, on the true map with the "
           "episodes' sensor, motion and end rule, bracketed LB <= OPT <= UB (docs/optimum.md). "
           "LB, UB: means over the maps; gap: mean (UB - LB) / UB. steps / UB and steps / LB: "
           "per map the mean over its successful episodes, then the mean over maps with a t "
           "interval; the planner takes between steps / UB and steps / LB times the optimum "
           "(always in steps).\n";
    if (limited) {
      out << "\n(limited): maps whose optimum ran into its time limit (optimum_time_limit); "
             "their bracket is wider than it could be, and may differ on another machine.\n";
    }
  }
  out << replayLinksMarkdown(r);
  return out.str();
}

std::string reportCsv(const Report& r) {
  std::ostringstream out;
  out << "map_set,map_group,width,height,planner,planned,episodes,failed,maps,mu,sigma,mu_se,"
         "mu_lo,mu_hi,steps_to_90,steps_to_95,steps_to_99,decisions,wall_ms,baseline,pairs,s,"
         "s_se,s_lo,s_hi,diff_mean,diff_lo,diff_hi,wilcoxon_w_plus,wilcoxon_n,wilcoxon_p,"
         "wilcoxon_exact,level,opt_maps,opt_lb,opt_ub,opt_gap,steps_over_ub,steps_over_ub_lo,"
         "steps_over_ub_hi,steps_over_lb,steps_over_lb_lo,steps_over_lb_hi\n";
  const auto num = [](double v) {
    if (!std::isfinite(v)) return std::string();
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.10g", v);
    return std::string(buffer);
  };
  for (const GroupStats& g : r.rows) {
    const bool cmp = !g.baseline.empty();
    out << g.map_set << ',' << g.map_group << ',' << g.width << ',' << g.height << ',' << g.planner
        << ',' << g.planned << ',' << g.episodes << ',' << g.failed << ',' << g.maps << ','
        << num(g.mu) << ',' << num(g.sigma) << ',' << num(g.mu_interval.se) << ','
        << num(g.mu_interval.lo) << ',' << num(g.mu_interval.hi) << ',' << num(g.steps_to[0]) << ','
        << num(g.steps_to[1]) << ',' << num(g.steps_to[2]) << ',' << num(g.decisions) << ','
        << num(g.wall_ms) << ',' << g.baseline << ',' << (cmp ? std::to_string(g.pairs) : "") << ','
        << (cmp ? num(g.improvement.s) : "") << ',' << (cmp ? num(g.improvement.se) : "") << ','
        << (cmp ? num(g.improvement.lo) : "") << ',' << (cmp ? num(g.improvement.hi) : "") << ','
        << (cmp ? num(g.difference.mean) : "") << ',' << (cmp ? num(g.difference.lo) : "") << ','
        << (cmp ? num(g.difference.hi) : "") << ',' << (cmp ? num(g.wilcoxon.w_plus) : "") << ','
        << (cmp ? std::to_string(g.wilcoxon.n) : "") << ',' << (cmp ? num(g.wilcoxon.p) : "") << ','
        << (cmp ? (g.wilcoxon.exact ? "1" : "0") : "") << ',' << num(r.level) << ',';
    const OptimumRatios& o = g.optimum;
    if (o.maps == 0) {
      out << ",,,,,,,,,,\n";
    } else {
      out << o.maps << ',' << num(o.lb) << ',' << num(o.ub) << ',' << num(o.gap) << ','
          << num(o.to_ub.mean) << ',' << num(o.to_ub.lo) << ',' << num(o.to_ub.hi) << ','
          << num(o.to_lb.mean) << ',' << num(o.to_lb.lo) << ',' << num(o.to_lb.hi) << '\n';
    }
  }
  return out.str();
}

std::string reportJson(const Report& r) {
  Json j;
  j["database"] = r.database;
  j["config_name"] = r.config_name;
  j["fingerprint"] = r.fingerprint;
  j["level"] = r.level;
  j["metric"] = toString(r.metric);
  j["jobs"] = r.jobs;
  j["results"] = r.results;
  j["optimum"] = r.has_optimum;
  Json rows = Json::array();
  for (const GroupStats& g : r.rows) {
    Json row;
    row["map_set"] = g.map_set;
    row["map_group"] = g.map_group;
    row["width"] = g.width;
    row["height"] = g.height;
    row["planner"] = g.planner;
    row["planned"] = g.planned;
    row["episodes"] = g.episodes;
    row["failed"] = g.failed;
    row["failed_by_status"] = g.failed_by_status;
    row["maps"] = g.maps;
    row["mu"] = number(g.mu);
    row["sigma"] = number(g.sigma);
    row["mu_se"] = number(g.mu_interval.se);
    row["mu_interval"] = {number(g.mu_interval.lo), number(g.mu_interval.hi)};
    row["steps_to"] = {{"90", number(g.steps_to[0])},
                       {"95", number(g.steps_to[1])},
                       {"99", number(g.steps_to[2])}};
    row["decisions"] = number(g.decisions);
    row["replay_jobs"] = {{"median", g.median_job}, {"most_steps", g.longest_job}};
    row["wall_ms"] = number(g.wall_ms);
    if (!g.baseline.empty()) {
      Json c;
      c["baseline"] = g.baseline;
      c["pairs"] = g.pairs;
      c["s"] = number(g.improvement.s);
      c["s_se"] = number(g.improvement.se);
      c["s_interval"] = {number(g.improvement.lo), number(g.improvement.hi)};
      c["difference_mean"] = number(g.difference.mean);
      c["difference_interval"] = {number(g.difference.lo), number(g.difference.hi)};
      c["wilcoxon"] = {{"w_plus", g.wilcoxon.w_plus}, {"n", g.wilcoxon.n},
                       {"zeros", g.wilcoxon.zeros},   {"z", number(g.wilcoxon.z)},
                       {"p", number(g.wilcoxon.p)},   {"exact", g.wilcoxon.exact}};
      row["comparison"] = c;
    }
    if (g.optimum.maps > 0) {
      const OptimumRatios& o = g.optimum;
      row["optimum"] = {{"maps", o.maps},
                        {"limited", o.limited},
                        {"lb", number(o.lb)},
                        {"ub", number(o.ub)},
                        {"gap", number(o.gap)},
                        {"steps_over_ub", number(o.to_ub.mean)},
                        {"steps_over_ub_interval", {number(o.to_ub.lo), number(o.to_ub.hi)}},
                        {"steps_over_lb", number(o.to_lb.mean)},
                        {"steps_over_lb_interval", {number(o.to_lb.lo), number(o.to_lb.hi)}}};
    }
    rows.push_back(row);
  }
  j["rows"] = rows;
  // Labels come from the database as stored: bytes that are not UTF-8 are
  // written as U+FFFD rather than refusing the whole report.
  return j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

std::string bandsCsv(const Report& r) {
  std::ostringstream out;
  out << "map_set,map_group,planner,step,mean,p10,p90\n";
  char line[64];
  for (const CoverageBand& b : r.bands) {
    for (std::size_t i = 0; i < b.steps.size(); ++i) {
      std::snprintf(line, sizeof line, ",%.4f,%.4f,%.4f\n", b.mean[i], b.p10[i], b.p90[i]);
      out << b.map_set << ',' << b.map_group << ',' << b.planner << ',' << b.steps[i] << line;
    }
  }
  return out.str();
}

namespace {

// Runs argv[0] (searched in PATH) and returns its exit status, or -1 when it
// cannot be started. `quiet` sends its output to /dev/null.
int runProcess(const std::vector<std::string>& args, bool quiet) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (quiet) {
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  }
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string findPython(const PlotOptions& plots) {
  std::vector<std::string> candidates;
  if (!plots.python.empty()) {
    candidates.push_back(plots.python);
  } else {
    if (const char* env = std::getenv("SCOUT_PYTHON"); env != nullptr && *env != '\0') {
      candidates.emplace_back(env);
    }
    candidates.emplace_back("python3");
    // Debian's python3-matplotlib lives in the system interpreter, which a
    // pyenv or venv python3 earlier in PATH does not see.
    candidates.emplace_back("/usr/bin/python3");
  }
  for (const std::string& python : candidates) {
    if (runProcess({python, "-c", "import matplotlib"}, true) == 0) return python;
  }
  return "";
}

std::filesystem::path plotScript(const PlotOptions& plots) {
  if (!plots.script.empty()) return plots.script;
  if (const char* env = std::getenv("SCOUT_PLOT_SCRIPT"); env != nullptr && *env != '\0') {
    return env;
  }
  return shippedFile("scripts/plot_report.py").value_or("scripts/plot_report.py");
}

}  // namespace

std::string runPlotScript(const std::string& name, const std::vector<std::string>& args) {
  const std::filesystem::path script = shippedFile("scripts/" + name).value_or("scripts/" + name);
  if (!std::filesystem::is_regular_file(script))
    return "the script " + script.string() + " is missing";
  const std::string python = findPython(PlotOptions{});
  if (python.empty()) return "no python3 that can import matplotlib was found";
  std::vector<std::string> argv{python, script.string()};
  argv.insert(argv.end(), args.begin(), args.end());
  const int rc = runProcess(argv, false);
  return rc == 0 ? "" : python + " " + script.string() + " exited with " + std::to_string(rc);
}

WrittenReport writeReport(const Report& report, const std::filesystem::path& dir,
                          const PlotOptions& plots) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw Error("cannot create the report folder " + dir.string() + ": " + ec.message());
  WrittenReport written;
  const auto put = [&](const std::string& name, const std::string& text) {
    const auto path = dir / name;
    io::writeFileAtomically(path, text);
    written.files.push_back(path);
  };
  put("report.md", reportMarkdown(report));
  put("summary.csv", reportCsv(report));
  put("summary.json", reportJson(report));
  put("coverage_bands.csv", bandsCsv(report));
  if (!plots.enabled) {
    written.plot_message = "plots not requested";
    return written;
  }
  const std::filesystem::path script = plotScript(plots);
  if (!std::filesystem::is_regular_file(script)) {
    written.plot_message =
        "plots skipped: the plotting script " + script.string() +
        " is missing (set SCOUT_PLOT_SCRIPT to scripts/plot_report.py, or SCOUT_SHARE_DIR to "
        "the folder holding scripts/)";
    return written;
  }
  const std::string python = findPython(plots);
  if (python.empty()) {
    written.plot_message =
        "plots skipped: no python3 that can import matplotlib was found (install Debian's "
        "python3-matplotlib, e.g. with scripts/install-deps.sh, or set SCOUT_PYTHON); the "
        "tables are written";
    return written;
  }
  std::vector<std::string> args{python,      script.string(),
                                "--summary", (dir / "summary.csv").string(),
                                "--bands",   (dir / "coverage_bands.csv").string(),
                                "--out",     dir.string()};
  args.insert(args.end(), plots.extra_args.begin(), plots.extra_args.end());
  const int rc = runProcess(args, false);
  if (rc != 0) {
    written.plot_message = "plots failed: " + python + " " + script.string() + " exited with " +
                           std::to_string(rc) + "; the tables are written";
    return written;
  }
  written.plotted = true;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string ext = entry.path().extension().string();
    if (ext == ".png" || ext == ".svg") written.files.push_back(entry.path());
  }
  std::sort(written.files.begin(), written.files.end());
  return written;
}

}  // namespace scout::experiment
