#pragma once
/// The files `scout run` writes for one episode: summary.json, trajectory.csv,
/// PNG snapshots and an animated GIF, all drawn after the run by replaying the
/// trajectory, and replay.html (viewer/replay_document.hpp).

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scout/episode/episode.hpp"
#include "scout/viewer/decision_record.hpp"
#include "scout/viewer/replay_document.hpp"
#include "scout/viz/image.hpp"

namespace scout::run {

/// A decision as the pictures and the replay need it: when, what was sampled,
/// every candidate and where it went.
using DecisionTrace = viewer::DecisionRecord;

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
  int gif_every = 0;   ///< steps per GIF frame, 0 = automatic
  bool replay = true;  ///< replay.html (when the output has the explored log)
};

/// Records what the pictures and the replay need (the decisions, the explored
/// count after every step and the explored cells in order) while an episode runs.
class TraceObserver : public EpisodeObserver {
 public:
  void onDecision(const Decision& decision, const Belief& belief, Cell agent,
                  std::int64_t step) override;
  void onStep(const Belief& belief, Cell agent, std::int64_t step, std::size_t covered,
              std::size_t coverable) override;

  std::vector<DecisionTrace> decisions;
  std::vector<std::size_t> explored;  ///< explored cells (all, not only C) after each step
  /// Row-major indices of the explored cells in the order explored (the belief's log).
  std::vector<std::uint32_t> explored_log;

 private:
  viewer::DecisionRecorder recorder_;
};

struct EpisodeOutput {
  const OccupancyGrid& truth;
  const EpisodeRecord& record;
  const std::vector<DecisionTrace>& decisions;
  const std::vector<std::size_t>& explored;  ///< explored cells after each step
  const SensorModel& sensor;
  /// TraceObserver::explored_log; null: no replay.html.
  const std::vector<std::uint32_t>* explored_log = nullptr;
  Connectivity connectivity = Connectivity::Four;  ///< the motion (for the coverable set C)
  std::string planner;                             ///< the planner's name (the replay's title)
};

/// Pixels per cell for a map: about 480 pixels across for snapshots.
int automaticScale(const OccupancyGrid& truth, int target_pixels);

/// Renders the belief at `step` (with overlays of the decision in force then).
viz::Image renderSnapshot(const EpisodeOutput& out, std::int64_t step, bool overlay, int scale);

/// Writes trajectory.csv, snapshot PNGs, episode.gif, summary.json (with
/// `parameters` merged in) and replay.html into `dir`; returns the paths written.
std::vector<std::filesystem::path> writeEpisodeFiles(const std::filesystem::path& dir,
                                                     const EpisodeOutput& out,
                                                     const PictureOptions& pictures,
                                                     const nlohmann::ordered_json& parameters);

/// One replay.html for several episodes on the same map and start (`scout run
/// --compare`); `parameters[i]` belongs to `outs[i]`, and every output needs its
/// explored log. Throws scout::Error when they do not share the map and start.
void writeCompareReplay(const std::filesystem::path& path, const std::vector<EpisodeOutput>& outs,
                        const std::vector<nlohmann::ordered_json>& parameters);

/// The record as JSON (all counters, milestones and the coverage curve).
nlohmann::ordered_json recordToJson(const EpisodeRecord& record);

}  // namespace scout::run
