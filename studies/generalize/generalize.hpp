#pragma once
/// The generality study (configs/generalize.toml): every family x sensor cell,
/// the learned planner and the look-ahead bound against the best classic
/// planner of the cell, chosen on development maps.
///
/// The design is an experiment config with two additions:
///   - [[worlds]]: each a [world] table (sensor, motion, end rule) with its
///     name, the map sets it is played on (`map_sets`), optionally `start`
///     and `episodes` (the config's keys, for that world) and `best_classic`
///     (map set = planner label: the choice made on development maps);
///   - per map set, `development`, `evaluation` and `quick` tables whose keys
///     replace the set's own in that mode (`skip = true` leaves the set out);
///   - per planner, `classic = true`: a candidate for a cell's best classic.
/// Each world becomes one ExperimentConfig (its own results database).

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "scout/experiment/config.hpp"
#include "scout/experiment/report.hpp"
#include "scout/experiment/runner.hpp"

namespace scout::experiment {

/// configs/generalize.toml of the source tree.
std::filesystem::path defaultGeneralizeConfig();

struct GeneralizeDesign {
  bool development = false;  ///< development maps (else evaluation maps)
  bool quick = false;        ///< the `quick` keys on top (2 maps per set in the shipped design)
  void validate() const {}
};

/// One world of the design: its experiment and what was chosen for it.
struct GeneralizeWorld {
  std::string name;
  ExperimentConfig config;
  std::vector<std::string> classic;                 ///< labels of the classic candidates
  std::map<std::string, std::string> best_classic;  ///< map set -> label (from the design)
};

/// Expands the design into its worlds, in file order; a world with no map set
/// left in this mode is left out. Throws ParseError naming the file, line and
/// key for a malformed design, ParameterError through the experiment parser.
std::vector<GeneralizeWorld> generalizeWorlds(const std::filesystem::path& toml,
                                              const GeneralizeDesign& design,
                                              const ModelFiles& models = noModelFiles());

/// The best classic planner of a map set on a report of its world: among
/// `classic`, the one with the lowest mu and no failed or missing episode.
/// "" when none qualifies.
std::string bestClassic(const Report& report, const std::string& map_set,
                        const std::vector<std::string>& classic);

/// One cell of the table: a world's map set, its best classic planner, and
/// every planner's row against it (ReportOptions::baseline = best).
struct GeneralizeCell {
  std::string world;
  std::string map_set;
  std::string best;                  ///< the best classic planner's label ("" when none finished)
  std::vector<std::string> classic;  ///< the world's classic candidates
  bool best_from_design = false;     ///< false: chosen on this report (development)
  std::vector<GroupStats> rows;      ///< every planner of the world on the set, vs best
};

/// The cells of one world from its results: `against` maps a baseline label
/// to the world's report with that baseline (a report per best classic).
std::vector<GeneralizeCell> generalizeCells(const GeneralizeWorld& world, const Report& plain,
                                            const std::map<std::string, Report>& against);

/// Markdown: a headline table (a row per cell: best classic and its mu, S of
/// learned, learned+nearest and the bound against it with 95 % intervals,
/// Wilcoxon p and maps won) and a detail table (S of every planner per cell).
/// `metric` names what mu and S are of.
std::string generalizeTables(const std::vector<GeneralizeCell>& cells, ReportMetric metric);

/// A whole study: every world run into `work`/<world>.sqlite (resumable;
/// `options.db` is ignored), then its cells by steps and by travel distance.
struct GeneralizeResult {
  std::vector<GeneralizeCell> steps;
  std::vector<GeneralizeCell> travel;
  std::size_t ran = 0;                           ///< episodes run now
  std::size_t already_done = 0;                  ///< found in the databases
  double seconds = 0;                            ///< [s] running
  std::vector<std::filesystem::path> databases;  ///< one per world, in order
};
GeneralizeResult runGeneralize(const std::vector<GeneralizeWorld>& worlds,
                               const std::filesystem::path& work, RunOptions options);

/// The cells as CSV (world, map_set, planner, baseline, mu, s, s_lo, s_hi, p,
/// pairs, failed), for the figure.
std::string generalizeCsv(const std::vector<GeneralizeCell>& cells);

}  // namespace scout::experiment
