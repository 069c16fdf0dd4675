#pragma once
/// H4 under every reading of the paper (issue 10): which readings are worth
/// running, the development sweep (every reading x delta, with and without H3),
/// how often H4 fires, and the final comparison on the evaluation maps.
///
/// Protocol: readings are compared on development maps only (base seed
/// kH4DevelopmentSeed); the best one by the rule of bestReading() is then run
/// once on the evaluation maps of configs/paper_delta.toml beside the paper's
/// delta table and today's default reading.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "scout/episode/episode.hpp"
#include "scout/experiment/config.hpp"
#include "scout/experiment/report.hpp"
#include "scout/heuristic/pocket_filter.hpp"
#include "studies/paper/comparison.hpp"
#include "studies/paper/designs.hpp"

namespace scout::paper {

/// Base seed of the H4 development maps: used by no other config (training
/// 91000001, calibration 77001.., evaluation 20240501 / 20240502, an earlier
/// development set 61000001).
inline constexpr std::uint64_t kH4DevelopmentSeed = 62000001;

/// Every combination of the five options (3 x 4 x 2 x 2 x 2 = 96), in a fixed order.
std::vector<PocketFilterReading> allReadings();

/// What a reading is worth in a world whose sensor is a square of side
/// `footprint_side` without occlusion (the paper's: 7).
struct ReadingVerdict {
  enum class Kind : std::uint8_t {
    Swept,     ///< H4 varies between candidates: measured
    Constant,  ///< the same H4 for every candidate of every decision
    SameAs,    ///< the same decisions as `same_as` (H4 differs by a constant)
  };
  Kind kind = Kind::Swept;
  PocketFilterReading same_as;
  std::string reason;  ///< why (empty when swept)
};
/// The proof in words: on temp_mask a filter no larger than the footprint is
/// always full (the scan at the point fills it; out of the grid counts as
/// explored); on temp-without-point one at least 2 smaller is (the previous
/// cell's scan, or the agent's own, covers it); under "gt" a filter whose
/// threshold is its largest sum never fires. With explored-free counting no
/// filter is always full (a known obstacle empties a cell).
ReadingVerdict classifyReading(const PocketFilterReading& reading, int footprint_side = 7,
                               const PocketFilterParams& filters = {});
/// The readings classifyReading() marks Swept (48 for the paper's world).
std::vector<PocketFilterReading> sweptReadings(int footprint_side = 7);

/// The development sweep.
struct H4Sweep {
  int maps = 40;     ///< 50 x 50 development maps
  int episodes = 3;  ///< per map (the paper's tuning used 28 x 10)
  std::uint64_t base_seed = kH4DevelopmentSeed;
  std::vector<int> deltas{10, 15, 20, 25, 30};
  std::vector<PocketFilterReading> readings = sweptReadings();
  RandomRectanglesParams generator;
  std::string map_set = "h4dev";
};
/// Planner label of a reading at a weight: "g1.d20.current.any.all.explored.ge"
/// (g1: 1:12:1 with H3, g0: 1:12:0).
std::string h4Label(int gamma, int delta, const PocketFilterReading& reading);
/// Labels of the two settings without H4: "1:12:1" and "1:12".
std::string h4BaselineLabel(int gamma);
/// The sweep: "1:12" (cost-utility), "1:12:1" (H3 from `model`, delta 0) and
/// per reading and delta both g1 and g0, each against its setting without H4.
/// The same jobs as configs/h4_readings.toml.
experiment::ExperimentConfig h4SweepConfig(const H4Sweep& sweep,
                                           const std::filesystem::path& model);

/// How often H4 fires, summed over decisions.
struct H4FireStats {
  std::int64_t decisions = 0;   ///< with at least one reachable candidate
  std::int64_t candidates = 0;  ///< reachable candidates evaluated
  std::int64_t fired = 0;       ///< candidates with H4 > 0
  std::int64_t any_fired = 0;   ///< decisions where some candidate has H4 > 0
  std::int64_t varied = 0;      ///< decisions where H4 differs between candidates
  std::int64_t changed = 0;     ///< decisions whose choice differs without delta * H4
  void add(const H4FireStats& other);
  [[nodiscard]] double firedShare() const;    ///< fired / candidates [%]
  [[nodiscard]] double variedShare() const;   ///< varied / decisions [%]
  [[nodiscard]] double changedShare() const;  ///< changed / decisions [%]
};
/// Counts H4 at every decision of an episode of a frontier planner with `weights`.
class H4FireObserver final : public EpisodeObserver {
 public:
  explicit H4FireObserver(const HeuristicWeights& weights) : weights_(weights) {}
  void onDecision(const Decision& decision, const Belief& belief, Cell agent,
                  std::int64_t step) override;
  [[nodiscard]] const H4FireStats& stats() const noexcept { return stats_; }

 private:
  HeuristicWeights weights_;
  H4FireStats stats_;
};
/// Runs the jobs of episode 0 of every map for every planner with delta > 0
/// that `which` accepts (all when empty) -- the same episodes as the results
/// -- and returns label -> fire statistics.
std::map<std::string, H4FireStats> measureFireRates(
    const experiment::ExperimentConfig& config, int threads,
    const std::function<bool(const experiment::PlannerSpec&)>& which = {});

/// One row per (setting, reading): fire statistics at delta 20 (or the middle
/// delta) and per delta mu and S against the setting without H4.
struct H4SweepRow {
  int gamma = 1;
  PocketFilterReading reading;
  H4FireStats fires;                       ///< at the fire delta
  std::vector<double> mu;                  ///< per delta [steps]
  std::vector<experiment::Improvement> s;  ///< per delta, vs the setting without H4 [%]
  [[nodiscard]] double meanS() const;      ///< mean of s over deltas [%]
};
std::vector<H4SweepRow> h4SweepRows(const experiment::Report& report, const H4Sweep& sweep,
                                    const std::map<std::string, H4FireStats>& fires);
/// Markdown table of one setting's rows, best mean S first.
std::string h4SweepTable(const std::vector<H4SweepRow>& rows, const H4Sweep& sweep, int gamma);
/// The rule fixed before the sweep ran: the reading with the highest mean S
/// over the deltas at 1:12:1 (the paper's setting for its delta table); ties
/// go to the earlier reading of the sweep.
PocketFilterReading bestReading(const std::vector<H4SweepRow>& rows);

/// The reading the development sweep chose (docs/results/h4.md has the numbers).
PocketFilterReading chosenReading();
/// Final comparison: the delta design (configs/paper_delta.toml, its evaluation
/// maps and H3 model) with the overrides `maps`; its planners
/// (today's reading: "1:12", "1:12:1", "delta10"
/// .. "delta30", the same jobs) with S against "1:12:1"; "best.delta10" .. for
/// `reading` against "1:12:1"; without H3, "g0.delta10" .. (today's reading)
/// and "g0.best.delta10" .. (`reading`) against "1:12".
experiment::ExperimentConfig h4FinalConfig(const DesignOverrides& maps,
                                           const PocketFilterReading& reading);
/// Rows of the final table for learnedTable(): the paper's delta table beside
/// today's reading and `reading`.
std::vector<LearnedRow> h4FinalRows(const PocketFilterReading& reading);

}  // namespace scout::paper
