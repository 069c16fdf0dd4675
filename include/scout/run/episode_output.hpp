#pragma once
/// The files `scout run` writes for one episode: summary.json, trajectory.csv,
/// PNG snapshots and an animated GIF, all drawn after the run by replaying the
/// trajectory.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scout/episode/episode.hpp"
#include "scout/viz/image.hpp"

namespace scout::run {

/// A decision as the pictures need it: when, what was sampled, where it went.
struct DecisionTrace {
  std::int64_t step = 0;
  std::vector<Cell> sampled;
  std::vector<Cell> path;
};

/// A snapshot request: a step, the first step reaching a coverage percentage,
/// or the end. Parsed from "120", "c50" or "end".
struct SnapshotSpec {
  enum class Kind { Step, Coverage, End } kind = Kind::End;
  double value = 0;
  std::string text;
};
std::vector<SnapshotSpec> parseSnapshotSpecs(const std::string& list);
/// The step a spec refers to in a finished episode.
std::int64_t resolveSnapshot(const SnapshotSpec& spec, const EpisodeRecord& record);

struct PictureOptions {
  std::vector<SnapshotSpec> snapshots;
  bool overlay = true;  ///< frontier points and the chosen path on snapshots
  int scale = 0;        ///< pixels per cell, 0 = automatic
  bool gif = true;
  int gif_every = 0;  ///< steps per GIF frame, 0 = automatic
};

/// Records what the pictures need (the decisions and the explored count after
/// every step) while an episode runs.
class TraceObserver : public EpisodeObserver {
 public:
  void onDecision(const Decision& decision, const Belief& belief, Cell agent,
                  std::int64_t step) override;
  void onStep(const Belief& belief, Cell agent, std::int64_t step, std::size_t covered,
              std::size_t coverable) override;

  std::vector<DecisionTrace> decisions;
  std::vector<std::size_t> explored;  ///< explored cells (all, not only C) after each step
};

struct EpisodeOutput {
  const OccupancyGrid& truth;
  const EpisodeRecord& record;
  const std::vector<DecisionTrace>& decisions;
  const std::vector<std::size_t>& explored;  ///< explored cells after each step
  const SensorModel& sensor;
};

/// Pixels per cell for a map: about 480 pixels across for snapshots.
int automaticScale(const OccupancyGrid& truth, int target_pixels);

/// Renders the belief at `step` (with overlays of the decision in force then).
viz::Image renderSnapshot(const EpisodeOutput& out, std::int64_t step, bool overlay, int scale);

/// Writes trajectory.csv, snapshot PNGs, episode.gif and summary.json (with
/// `parameters` merged in) into `dir`; returns the paths written.
std::vector<std::filesystem::path> writeEpisodeFiles(const std::filesystem::path& dir,
                                                     const EpisodeOutput& out,
                                                     const PictureOptions& pictures,
                                                     const nlohmann::ordered_json& parameters);

/// The record as JSON (all counters, milestones and the coverage curve).
nlohmann::ordered_json recordToJson(const EpisodeRecord& record);

}  // namespace scout::run
