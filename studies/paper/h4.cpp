#include "studies/paper/h4.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <mutex>
#include <sstream>

#include "scout/core/error.hpp"
#include "scout/core/worker_pool.hpp"
#include "scout/experiment/jobs.hpp"
#include "scout/experiment/learn_model_files.hpp"
#include "scout/rollout/planner_factory.hpp"
#include "studies/paper/published.hpp"

namespace scout::paper {

using namespace experiment;

std::vector<PocketFilterReading> allReadings() {
  std::vector<PocketFilterReading> out;
  for (const auto mask :
       {PocketFilterMask::Current, PocketFilterMask::Temp, PocketFilterMask::TempWithoutPoint}) {
    for (const auto counts : {PocketFilterCounts::Explored, PocketFilterCounts::ExploredFree}) {
      for (const auto compare : {PocketFilterCompare::AtLeast, PocketFilterCompare::Above}) {
        for (const auto set : {PocketFilterSet::All, PocketFilterSet::LargerThanFootprint}) {
          for (const auto combine : {PocketFilterCombine::Any, PocketFilterCombine::All,
                                     PocketFilterCombine::Count, PocketFilterCombine::Fraction}) {
            out.push_back({mask, combine, set, counts, compare});
          }
        }
      }
    }
  }
  return out;
}

namespace {

PocketFilterParams withReading(PocketFilterParams p, const PocketFilterReading& r) {
  p.combine = r.combine;
  p.set = r.set;
  p.counts = r.counts;
  p.compare = r.compare;
  return p;
}

std::string filterName(std::size_t f) { return "F" + std::to_string(f + 1); }

ReadingVerdict constant(const std::string& reason) {
  return {ReadingVerdict::Kind::Constant, {}, reason};
}

}  // namespace

ReadingVerdict classifyReading(const PocketFilterReading& r, int side,
                               const PocketFilterParams& filters) {
  const PocketFilterParams p = withReading(filters, r);
  std::array<bool, 3> active{};
  try {
    active = activeFilters(p, side);
  } catch (const ParameterError&) {
    return constant("constant 0: no filter is larger than the footprint");
  }
  const int used = static_cast<int>(std::count(active.begin(), active.end(), true));
  if (used == 1 && r.combine != PocketFilterCombine::Any) {
    PocketFilterReading any = r;
    any.combine = PocketFilterCombine::Any;
    return {ReadingVerdict::Kind::SameAs, any,
            "one filter in use, so " + std::string(toString(r.combine)) + " equals any"};
  }
  int always = 0;
  int never = 0;
  std::vector<std::size_t> varying;
  std::string always_names;
  std::string never_names;
  for (std::size_t f = 0; f < active.size(); ++f) {
    if (!active[f]) continue;
    const int s = p.sizes[f];
    const int allowed =
        s * s - 1 - p.thresholds[f] - (r.compare == PocketFilterCompare::Above ? 1 : 0);
    const bool full = r.counts == PocketFilterCounts::Explored &&
                      ((r.mask == PocketFilterMask::Temp && s <= side) ||
                       (r.mask == PocketFilterMask::TempWithoutPoint && s + 2 <= side));
    if (allowed < 0) {
      ++never;
      never_names += (never_names.empty() ? "" : ", ") + filterName(f);
    } else if (full) {
      ++always;
      always_names += (always_names.empty() ? "" : ", ") + filterName(f);
    } else {
      varying.push_back(f);
    }
  }
  const std::string full_why =
      r.mask == PocketFilterMask::Temp
          ? " (no larger than the footprint, so full on temp_mask)"
          : " (the previous cell's scan fills it on temp_mask without the point's scan)";
  const std::string never_why = " (its threshold is its largest sum, so never above it)";
  switch (r.combine) {
    case PocketFilterCombine::Any:
      if (always > 0) {
        return constant("constant 1: " + always_names +
                        (always > 1 ? " always fire" : " always fires") + full_why);
      }
      if (varying.empty())
        return constant("constant 0: " + never_names + " never fires" + never_why);
      break;
    case PocketFilterCombine::All:
      if (never > 0) return constant("constant 0: " + never_names + " never fires" + never_why);
      if (varying.empty()) return constant("constant 1: every filter always fires" + full_why);
      break;
    case PocketFilterCombine::Count:
    case PocketFilterCombine::Fraction:
      if (varying.empty()) return constant("constant: no filter varies");
      break;
  }
  // H4 = k + F_v (k the filters that always fire) is the single-filter
  // reading of F_v shifted by a constant, which every candidate shares.
  const bool shifted_single = varying.size() == 1 && r.combine != PocketFilterCombine::Fraction &&
                              (r.combine != PocketFilterCombine::All || always == used - 1) &&
                              (r.combine != PocketFilterCombine::Any || never == used - 1);
  if (shifted_single && r.set == PocketFilterSet::All) {
    PocketFilterReading single = r;
    single.set = PocketFilterSet::LargerThanFootprint;
    single.combine = PocketFilterCombine::Any;
    std::array<bool, 3> larger{};
    try {
      larger = activeFilters(withReading(filters, single), side);
    } catch (const ParameterError&) {
      larger = {};
    }
    std::array<bool, 3> only{};
    only[varying.front()] = true;
    if (larger == only) {
      const int k = r.combine == PocketFilterCombine::Count ? always : 0;
      return {ReadingVerdict::Kind::SameAs, single,
              "H4 = " + std::to_string(k) + " + " + filterName(varying.front()) +
                  " for every candidate: the decisions of " + readingName(single)};
    }
  }
  return {};
}

std::vector<PocketFilterReading> sweptReadings(int footprint_side) {
  std::vector<PocketFilterReading> out;
  for (const PocketFilterReading& r : allReadings()) {
    if (classifyReading(r, footprint_side).kind == ReadingVerdict::Kind::Swept) out.push_back(r);
  }
  return out;
}

std::string h4Label(int gamma, int delta, const PocketFilterReading& reading) {
  return "g" + std::to_string(gamma) + ".d" + std::to_string(delta) + "." + readingName(reading);
}

std::string h4BaselineLabel(int gamma) { return gamma != 0 ? "1:12:1" : "1:12"; }

namespace {

void setReading(PlannerSpec& p, const PocketFilterReading& r) {
  EvaluatorParams& e = p.config.frontier.evaluator;
  e.filter_mask = r.mask;
  e.filters = withReading(e.filters, r);
}

// The paper planner 1:12:gamma:delta; `model` is a checked model spec (gamma 1)
// or empty (gamma 0).
PlannerSpec paperPlanner(const std::string& label, int gamma, int delta, const ModelSpec& model) {
  PlannerSpec p;
  p.label = label;
  p.config = defaultPlannerConfig("paper");
  p.config.frontier.evaluator.weights = {1, 12, static_cast<double>(gamma),
                                         static_cast<double>(delta)};
  p.config.frontier.sampling = {15, 12};
  if (gamma != 0) p.model = model;
  return p;
}

ModelSpec checkedModel(const std::filesystem::path& path) {
  PlannerSpec probe;
  probe.label = "probe";
  probe.config = defaultPlannerConfig("paper");
  probe.model.path = path.lexically_normal();
  checkModel(probe);
  return probe.model;
}

ExperimentConfig finish(ExperimentConfig config) {
  config.source_name = "scout reproduce h4";
  config.validate();
  config.source_text = configToToml(config);
  return config;
}

}  // namespace

ExperimentConfig h4SweepConfig(const H4Sweep& sweep, const std::filesystem::path& model_path) {
  const ModelSpec model = checkedModel(model_path);
  ExperimentConfig config;
  config.name = "H4 readings (development maps)";
  config.episodes = sweep.episodes;
  // The world, the map set and the planner 1:12 of the paper's params design,
  // on development maps.
  const ExperimentConfig params = loadDesign(PaperDesign::Params);
  config.world = params.world;
  MapSetSpec set = params.map_sets.at(0);
  set.name = sweep.map_set;
  RandomRectanglesParams generator = sweep.generator;
  generator.width = generator.height = set.sizes.at(0).width;
  set.generator.emplace(std::in_place_type<RandomRectanglesParams>, generator);
  set.count = sweep.maps;
  set.base_seed = sweep.base_seed;
  config.map_sets.push_back(set);
  config.planners.push_back(params.planners.at(
      static_cast<std::size_t>(std::max(0, params.plannerIndex(h4BaselineLabel(0))))));
  config.planners.push_back(paperPlanner(h4BaselineLabel(1), 1, 0, model));
  config.planners.back().baseline = h4BaselineLabel(0);
  for (const int gamma : {1, 0}) {
    for (const PocketFilterReading& r : sweep.readings) {
      for (const int delta : sweep.deltas) {
        PlannerSpec p = paperPlanner(h4Label(gamma, delta, r), gamma, delta, model);
        setReading(p, r);
        p.baseline = h4BaselineLabel(gamma);
        config.planners.push_back(std::move(p));
      }
    }
  }
  return finish(std::move(config));
}

void H4FireStats::add(const H4FireStats& o) {
  decisions += o.decisions;
  candidates += o.candidates;
  fired += o.fired;
  any_fired += o.any_fired;
  varied += o.varied;
  changed += o.changed;
}

namespace {
double share(std::int64_t part, std::int64_t whole) {
  return whole == 0 ? 0 : 100.0 * static_cast<double>(part) / static_cast<double>(whole);
}
}  // namespace

double H4FireStats::firedShare() const { return share(fired, candidates); }
double H4FireStats::variedShare() const { return share(varied, decisions); }
double H4FireStats::changedShare() const { return share(changed, decisions); }

void H4FireObserver::onDecision(const Decision& decision, const Belief& /*belief*/, Cell /*agent*/,
                                std::int64_t /*step*/) {
  const std::vector<Candidate>& cs = decision.candidates;
  if (cs.empty() || decision.chosen < 0) return;
  ++stats_.decisions;
  stats_.candidates += static_cast<std::int64_t>(cs.size());
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  int best = -1;
  double best_score = 0;
  for (std::size_t i = 0; i < cs.size(); ++i) {
    const Candidate& c = cs[i];
    stats_.fired += c.h4 > 0;
    lo = std::min(lo, c.h4);
    hi = std::max(hi, c.h4);
    // The evaluator's score without its last term, in the same order.
    const double without = weights_.alpha * c.h1 - weights_.beta * c.h2 + weights_.gamma * c.h3;
    if (best < 0 || without > best_score) {
      best = static_cast<int>(i);
      best_score = without;
    }
  }
  stats_.any_fired += hi > 0;
  stats_.varied += lo != hi;
  stats_.changed += best != decision.chosen;
}

std::map<std::string, H4FireStats> measureFireRates(
    const ExperimentConfig& config, int threads,
    const std::function<bool(const PlannerSpec&)>& which) {
  std::vector<Job> jobs;
  for (Job& job : expandJobs(config)) {
    const PlannerSpec& p = config.planners[job.planner_index];
    if (job.episode == 0 && p.config.usesFrontierParams() &&
        p.config.frontier.evaluator.weights.delta > 0 && (!which || which(p))) {
      jobs.push_back(std::move(job));
    }
  }
  std::map<std::string, H4FireStats> out;
  std::mutex mutex;
  std::size_t next = 0;
  bool failed = false;  // after an error, no new job starts
  runWorkers(static_cast<std::size_t>(std::max(1, threads)), [&](std::size_t /*worker*/) {
    std::map<std::size_t, std::unique_ptr<FutureReturnModel>> models;
    std::size_t cached_map = SIZE_MAX;
    OccupancyGrid map;
    try {
      while (true) {
        std::size_t i = 0;
        {
          const std::lock_guard lock(mutex);
          if (next >= jobs.size() || failed) return;
          i = next++;
        }
        const Job& job = jobs[i];
        const PlannerSpec& p = config.planners[job.planner_index];
        const std::size_t map_key =
            job.set_index * 1000003 + static_cast<std::size_t>(job.map_index);
        if (map_key != cached_map) {
          map = buildMap(config, job);
          cached_map = map_key;
        }
        const std::optional<Cell> start = jobStart(config, job, map);
        if (!start) continue;
        auto& model = models[job.planner_index];
        if (!model) model = loadPlannerModel(p);
        const auto planner = makePlanner(p.config, config.world.sensor, {.h3 = model.get()});
        H4FireObserver observer(p.config.frontier.evaluator.weights);
        runEpisode(map, *start, *planner, jobEpisodeParams(config, job), &observer);
        const std::lock_guard lock(mutex);
        out[p.label].add(observer.stats());
      }
    } catch (...) {
      {
        const std::lock_guard lock(mutex);
        failed = true;
      }
      throw;  // runWorkers rethrows the first
    }
  });
  return out;
}

double H4SweepRow::meanS() const {
  if (s.empty()) return 0;
  double sum = 0;
  for (const Improvement& i : s) sum += i.s;
  return sum / static_cast<double>(s.size());
}

namespace {

int fireDelta(const H4Sweep& sweep) {
  if (std::find(sweep.deltas.begin(), sweep.deltas.end(), 20) != sweep.deltas.end()) return 20;
  return sweep.deltas.at(sweep.deltas.size() / 2);
}

const GroupStats& requireRow(const Report& report, const std::string& map_set,
                             const std::string& label) {
  const GroupStats* g = findRow(report, map_set, "50x50", label);
  if (g == nullptr) throw Error("the results have no row for planner " + label);
  return *g;
}

std::string fixed(const char* format, double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, v);
  return buffer;
}

}  // namespace

std::vector<H4SweepRow> h4SweepRows(const Report& report, const H4Sweep& sweep,
                                    const std::map<std::string, H4FireStats>& fires) {
  std::vector<H4SweepRow> rows;
  for (const int gamma : {1, 0}) {
    for (const PocketFilterReading& r : sweep.readings) {
      H4SweepRow row;
      row.gamma = gamma;
      row.reading = r;
      const auto f = fires.find(h4Label(gamma, fireDelta(sweep), r));
      if (f != fires.end()) row.fires = f->second;
      for (const int delta : sweep.deltas) {
        const GroupStats& g = requireRow(report, sweep.map_set, h4Label(gamma, delta, r));
        row.mu.push_back(g.mu);
        row.s.push_back(g.improvement);
      }
      rows.push_back(std::move(row));
    }
  }
  return rows;
}

std::string h4SweepTable(const std::vector<H4SweepRow>& all, const H4Sweep& sweep, int gamma) {
  std::vector<const H4SweepRow*> rows;
  for (const H4SweepRow& r : all) {
    if (r.gamma == gamma) rows.push_back(&r);
  }
  std::stable_sort(rows.begin(), rows.end(), [](const H4SweepRow* a, const H4SweepRow* b) {
    return a->meanS() > b->meanS();
  });
  std::ostringstream out;
  const int fd = fireDelta(sweep);
  out << "| reading | fires % of candidates (delta " << fd << ") | decisions where H4 varies % | "
      << "decisions H4 changes % |";
  for (const int d : sweep.deltas) out << " mu, S % (delta " << d << ") |";
  out << " mean S % |\n|---|---:|---:|---:|";
  for (std::size_t i = 0; i < sweep.deltas.size(); ++i) out << "---:|";
  out << "---:|\n";
  for (const H4SweepRow* r : rows) {
    out << "| " << readingName(r->reading)
        << (r->reading == PocketFilterReading{} ? " (today)" : "") << " | "
        << fixed("%.1f", r->fires.firedShare()) << " | " << fixed("%.1f", r->fires.variedShare())
        << " | " << fixed("%.1f", r->fires.changedShare()) << " |";
    for (std::size_t i = 0; i < r->mu.size(); ++i) {
      out << " " << fixed("%.1f", r->mu[i]) << " (" << fixed("%+.2f", r->s[i].s) << ") |";
    }
    out << " " << fixed("%+.2f", r->meanS()) << " |\n";
  }
  return out.str();
}

PocketFilterReading bestReading(const std::vector<H4SweepRow>& rows) {
  const H4SweepRow* best = nullptr;
  for (const H4SweepRow& r : rows) {
    if (r.gamma != 1) continue;
    if (best == nullptr || r.meanS() > best->meanS()) best = &r;
  }
  if (best == nullptr) throw Error("the H4 sweep has no row at 1:12:1");
  return best->reading;
}

// Chosen by bestReading() on the development sweep (docs/results/h4.md, 40 maps
// x 3 episodes, base seed 62000001): F3 alone on temp_mask, mean S +1.49 % at
// 1:12:1 against +0.51 % for today's reading.
PocketFilterReading chosenReading() {
  return {PocketFilterMask::Temp, PocketFilterCombine::Any, PocketFilterSet::LargerThanFootprint,
          PocketFilterCounts::Explored, PocketFilterCompare::AtLeast};
}

ExperimentConfig h4FinalConfig(const DesignOverrides& maps, const PocketFilterReading& reading) {
  ExperimentConfig config = loadDesign(PaperDesign::Delta, maps);
  config.name = "H4: today's reading and " + readingName(reading) + " (evaluation maps)";
  for (PlannerSpec& p : config.planners) {
    if (p.label.rfind("delta", 0) == 0) p.baseline = h4BaselineLabel(1);
  }
  const ModelSpec checked = config.planners.at(1).model;
  for (const PaperSweepPoint& point : kPaperDeltas) {
    PlannerSpec p =
        paperPlanner("best.delta" + std::to_string(point.value), 1, point.value, checked);
    setReading(p, reading);
    p.baseline = h4BaselineLabel(1);
    config.planners.push_back(std::move(p));
  }
  for (const bool best : {false, true}) {
    for (const PaperSweepPoint& point : kPaperDeltas) {
      PlannerSpec p = paperPlanner(
          std::string("g0.") + (best ? "best." : "") + "delta" + std::to_string(point.value), 0,
          point.value, checked);
      if (best) setReading(p, reading);
      p.baseline = h4BaselineLabel(0);
      config.planners.push_back(std::move(p));
    }
  }
  return finish(std::move(config));
}

std::vector<LearnedRow> h4FinalRows(const PocketFilterReading& reading) {
  const double mu0 = kPaperParamsGamma0[kPaperRow1To12].mu;  // 1:12, gamma 0
  const double mu1 = kPaperStateSizes[2].mu;                 // 1:12:1, d = 40
  const std::string name = readingName(reading);
  std::vector<LearnedRow> rows{
      {"1:12, no H3, no H4", "1:12", "50x50", mu0},
      {"1:12:1, no H4", "1:12:1", "50x50", mu1, kNoValue, 100 * (mu0 - mu1) / mu0}};
  for (const bool best : {false, true}) {
    for (const PaperSweepPoint& p : kPaperDeltas) {
      rows.push_back(
          {(best ? name : std::string("today's reading")) + ", 1:12:1:" + std::to_string(p.value),
           (best ? "best.delta" : "delta") + std::to_string(p.value), "50x50", p.mu, kNoValue,
           100 * (mu1 - p.mu) / mu1});
    }
  }
  for (const bool best : {false, true}) {
    for (const PaperSweepPoint& p : kPaperDeltas) {
      rows.push_back(
          {(best ? name : std::string("today's reading")) + ", 1:12:0:" + std::to_string(p.value),
           std::string("g0.") + (best ? "best." : "") + "delta" + std::to_string(p.value)});
    }
  }
  return rows;
}

}  // namespace scout::paper
