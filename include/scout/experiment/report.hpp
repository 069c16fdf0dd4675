#pragma once
/// The report of a results database: per (map set, map size, planner) the
/// paper's mu and sigma with a confidence interval, the improvement S against
/// the planner's baseline with a paired interval and a Wilcoxon p-value, steps
/// to 90 / 95 / 99 % coverage, and coverage-vs-step bands; written as Markdown,
/// CSV and JSON, with plots drawn by scripts/plot_report.py (matplotlib).
///
/// Failed episodes (step cap, no reachable frontier) are never averaged in:
/// a map's mean is over its successful episodes, a map with none is left out
/// of that planner's mu, every row reports its failed episodes, and a paired
/// comparison uses only the maps where both planners have a mean. Rows with
/// failures or unfinished jobs are flagged in the Markdown table.

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "scout/experiment/statistics.hpp"
#include "scout/experiment/store.hpp"

namespace scout::experiment {

/// What mu, sigma and S are computed on.
enum class ReportMetric : std::uint8_t {
  Steps,   ///< steps taken [steps] (the paper's)
  Travel,  ///< travel distance [cells]: 1 per straight step, sqrt(2) per diagonal one
};
/// "steps", "travel".
const char* toString(ReportMetric metric) noexcept;
/// The inverse of toString; throws ParameterError naming `parameter` otherwise.
ReportMetric parseReportMetric(const std::string& text, const std::string& parameter = "metric");

struct ReportOptions {
  double level = 0.95;  ///< confidence level of every interval, (0, 1)
  /// Compare every other planner with this one instead of the stored
  /// baselines ("" = the config's baselines).
  std::string baseline;
  ReportMetric metric = ReportMetric::Steps;
  void validate() const;
};

/// How many times the offline optimum a planner takes (issue 24), from the
/// optimum cache of a database made with `optimum = true`. Per successful
/// episode steps / UB and steps / LB of its map and start (always steps, also
/// under ReportMetric::Travel; LB bounds travel too, so steps / LB <= travel /
/// LB), averaged per map, then a mean over maps with a t interval
/// (meanInterval), as mu. Maps whose optimum is infeasible, unknown or 0 are
/// left out of that ratio.
struct OptimumRatios {
  std::size_t maps = 0;     ///< maps with an optimum and a successful episode
  MeanInterval to_ub;       ///< steps / UB (>= OPT / UB, so at least ~1 in practice)
  MeanInterval to_lb;       ///< steps / LB (an upper bound on steps / OPT)
  double lb = 0;            ///< [steps] mean over those maps of LB
  double ub = 0;            ///< [steps] mean over those maps of UB
  double gap = 0;           ///< mean over those maps of (UB - LB) / UB
  std::size_t limited = 0;  ///< of those maps, with a time limit that bound
};

/// One row: a planner on one group of maps (a map set at one size).
struct GroupStats {
  std::string map_set;
  std::string map_group;  ///< "WxH" or "files"
  std::string planner;
  int width = 0;             ///< [cells]; 0 when the group's maps differ in size
  int height = 0;            ///< [cells]
  std::size_t planned = 0;   ///< episodes in the job list
  std::size_t episodes = 0;  ///< episodes with a result
  std::size_t failed = 0;    ///< of which failed (not in mu)
  /// The failed episodes by kind: EpisodeStatus name (toString) -> count.
  std::map<std::string, std::size_t> failed_by_status;
  std::size_t maps = 0;      ///< maps with at least one successful episode
  double mu = 0;             ///< [steps] mean over maps of the per-map mean steps (or travel)
  double sigma = 0;          ///< [steps^2] the paper's "variance" of per-map means
  MeanInterval mu_interval;  ///< mean, SE and t interval of mu over maps
  /// [steps] mean over maps of the per-map mean first step reaching 90 / 95 / 99 %.
  std::array<double, 3> steps_to{};
  double decisions = 0;  ///< mean per episode
  double wall_ms = 0;    ///< [ms] mean per episode
  // The comparison with the baseline (empty baseline: none).
  std::string baseline;
  std::size_t pairs = 0;    ///< maps with a mean for both
  Improvement improvement;  ///< S [%] and its interval
  MeanInterval difference;  ///< per-map mu_b - mu_v [steps]
  WilcoxonResult wilcoxon;  ///< on the per-map means, baseline minus variant
  OptimumRatios optimum;    ///< maps = 0 when the database holds no optima
  /// The job keys of the successful episodes with the median and with the most
  /// steps ("" when none): the episodes report.md links to their replays
  /// (`scout experiment replay`, docs/viewer.md).
  std::string median_job;
  std::string longest_job;
};

/// The folder, relative to the report's, where report.md expects the replay of
/// job `key` ("replays/" and the key with '/' as '_').
std::string replayFolder(const std::string& key);

/// Coverage-vs-step band of a planner on a group: at each sampled step, the
/// mean and the 10 % / 90 % quantiles over episodes of the covered percentage
/// of C (an episode that ended keeps its final coverage).
struct CoverageBand {
  std::string map_set;
  std::string map_group;
  std::string planner;
  std::vector<std::int64_t> steps;
  std::vector<double> mean;  ///< [% of C]
  std::vector<double> p10;   ///< [% of C]
  std::vector<double> p90;   ///< [% of C]
};

struct Report {
  std::string database;
  std::string config_name;
  std::string fingerprint;
  double level = 0.95;
  ReportMetric metric = ReportMetric::Steps;  ///< what mu and S are of
  std::size_t jobs = 0;
  std::size_t results = 0;
  bool has_optimum = false;      ///< some row has OptimumRatios
  std::vector<GroupStats> rows;  ///< by map set, group, planner in config order
  std::vector<CoverageBand> bands;
};

/// Computes the report from every result in the store.
Report buildReport(const ResultStore& store, const ReportOptions& options = {});
/// The row of a planner on a group, or null.
const GroupStats* findRow(const Report& report, const std::string& map_set,
                          const std::string& map_group, const std::string& planner);

std::string reportMarkdown(const Report& report);
std::string reportCsv(const Report& report);
std::string reportJson(const Report& report);
std::string bandsCsv(const Report& report);

struct PlotOptions {
  bool enabled = true;
  /// The plotting script; "" = $SCOUT_PLOT_SCRIPT, else the shipped one
  /// (scripts/plot_report.py in core/data_dir.hpp's folder).
  std::filesystem::path script;
  /// Python interpreter; "" = $SCOUT_PYTHON, else the first of python3 and
  /// /usr/bin/python3 that can import matplotlib.
  std::string python;
  /// More arguments for the script (e.g. "--panels").
  std::vector<std::string> extra_args;
};

struct WrittenReport {
  std::vector<std::filesystem::path> files;
  bool plotted = false;
  std::string plot_message;  ///< why there are no plots, when there are none
};

/// Writes report.md, summary.csv, summary.json, coverage_bands.csv and, when
/// python3 with matplotlib is found, s_vs_size.{png,svg} and
/// coverage_<set>_<group>.{png,svg} into `dir`. Without matplotlib the tables
/// are still written and plot_message says what to install.
WrittenReport writeReport(const Report& report, const std::filesystem::path& dir,
                          const PlotOptions& plots = {});

/// Runs the shipped script scripts/`name` (or $SCOUT_SHARE_DIR's) with
/// `args`, under the python writeReport finds. "" when it ran, else why not.
std::string runPlotScript(const std::string& name, const std::vector<std::string>& args);

}  // namespace scout::experiment
