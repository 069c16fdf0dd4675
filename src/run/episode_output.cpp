#include "scout/run/episode_output.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "scout/core/error.hpp"
#include "scout/episode/replay.hpp"
#include "scout/frontier/frontier.hpp"
#include "scout/io/atomic_file.hpp"
#include "scout/planner/planner_registry.hpp"
#include "scout/viz/episode_frame.hpp"
#include "scout/world/coverage.hpp"

namespace scout::run {

void TraceObserver::onDecision(const Decision& decision, const Belief& belief, Cell agent,
                               std::int64_t step) {
  decisions.push_back(recorder_.record(decision, agent, step, belief.width()));
}

void TraceObserver::onStep(const Belief& belief, Cell, std::int64_t, std::size_t, std::size_t) {
  explored.push_back(belief.exploredCount());
  // The log only grows during an episode: copy what is new since the last step.
  const std::vector<std::uint32_t>& log = belief.exploredLog();
  if (log.size() > explored_log.size()) {
    explored_log.insert(explored_log.end(), log.begin() + static_cast<long>(explored_log.size()),
                        log.end());
  }
}

std::vector<SnapshotSpec> parseSnapshotSpecs(const std::string& list) {
  std::vector<SnapshotSpec> specs;
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (item.empty()) continue;
    SnapshotSpec spec;
    spec.text = item;
    try {
      std::size_t used = 0;
      if (item == "end") {
        spec.kind = SnapshotSpec::Kind::End;
      } else if (item[0] == 'c') {
        spec.kind = SnapshotSpec::Kind::Coverage;
        spec.value = std::stod(item.substr(1), &used);
        if (used != item.size() - 1 || spec.value < 0 || spec.value > 100) throw std::exception();
      } else {
        spec.kind = SnapshotSpec::Kind::Step;
        spec.value = static_cast<double>(std::stoll(item, &used));
        if (used != item.size() || spec.value < 0) throw std::exception();
      }
    } catch (const std::exception&) {
      throw ParameterError("--snapshots", item,
                           "a step (120), a coverage percentage (c50, 0 .. 100) or end");
    }
    specs.push_back(spec);
  }
  return specs;
}

std::int64_t resolveSnapshot(const SnapshotSpec& spec, const EpisodeRecord& record) {
  switch (spec.kind) {
    case SnapshotSpec::Kind::Step:
      return std::min(static_cast<std::int64_t>(spec.value), record.steps);
    case SnapshotSpec::Kind::Coverage: {
      const double need = spec.value / 100.0 * static_cast<double>(record.coverable);
      for (std::size_t s = 0; s < record.covered.size(); ++s) {
        if (static_cast<double>(record.covered[s]) + 1e-9 >= need) {
          return static_cast<std::int64_t>(s);
        }
      }
      return record.steps;
    }
    case SnapshotSpec::Kind::End:
      break;
  }
  return record.steps;
}

int automaticScale(const OccupancyGrid& truth, int target_pixels) {
  return std::max(1, target_pixels / std::max(truth.width(), truth.height()));
}

namespace {

// The decision in force at `step`: the last one made at or before it.
const DecisionTrace* decisionAt(const std::vector<DecisionTrace>& decisions, std::int64_t step) {
  const DecisionTrace* current = nullptr;
  for (const DecisionTrace& d : decisions) {
    if (d.step > step) break;
    current = &d;
  }
  return current;
}

viz::Image render(const EpisodeOutput& out, const EpisodeReplay& replay, bool overlay, int scale) {
  viz::FrameOverlay frame;
  const std::int64_t step = replay.step();
  frame.trail.assign(out.record.trajectory.begin(),
                     out.record.trajectory.begin() + static_cast<long>(step) + 1);
  if (overlay) {
    sobelFrontier(replay.belief().mask(), replay.belief().map(), replay.agent(), frame.frontier);
    if (const DecisionTrace* d = decisionAt(out.decisions, step)) {
      frame.candidates = d->sampled;
      frame.path = d->chosenPath();
    }
  }
  return viz::upscale(viz::renderBelief(replay.belief().map(), replay.agent(), frame), scale);
}

std::string trajectoryCsv(const EpisodeOutput& out) {
  std::ostringstream csv;
  csv << "step,x,y,explored,covered\n";
  for (std::size_t s = 0; s < out.record.trajectory.size(); ++s) {
    const Cell c = out.record.trajectory[s];
    csv << s << ',' << c.x << ',' << c.y << ',' << out.explored[s] << ',' << out.record.covered[s]
        << '\n';
  }
  return csv.str();
}

viewer::ScoreMeaning scoreMeaning(const std::string& planner) {
  if (planner.empty()) return viewer::ScoreMeaning::Heuristic;
  switch (plannerKind(planner)) {
    case PlannerKind::Lookahead:
      return viewer::ScoreMeaning::RolloutCost;
    case PlannerKind::Learned:
      return viewer::ScoreMeaning::CostToGo;
    case PlannerKind::Classic:
      break;
  }
  return viewer::ScoreMeaning::Heuristic;
}

viewer::ReplayEpisode replayEpisode(const EpisodeOutput& out,
                                    const nlohmann::ordered_json& parameters) {
  nlohmann::ordered_json summary = parameters;
  summary["result"] = recordToJson(out.record);
  return viewer::ReplayEpisode{out.planner.empty() ? "episode" : out.planner,
                               scoreMeaning(out.planner),
                               out.record,
                               out.decisions,
                               *out.explored_log,
                               out.explored,
                               std::move(summary)};
}

Mask coverableSet(const EpisodeOutput& out) {
  return coverageTarget(out.truth, out.record.trajectory.front(), out.connectivity).coverable;
}

}  // namespace

void writeCompareReplay(const std::filesystem::path& path, const std::vector<EpisodeOutput>& outs,
                        const std::vector<nlohmann::ordered_json>& parameters) {
  if (outs.empty() || outs.size() != parameters.size()) {
    throw Error("compare replay: one set of parameters per episode expected");
  }
  std::vector<viewer::ReplayEpisode> episodes;
  for (std::size_t i = 0; i < outs.size(); ++i) {
    const EpisodeOutput& o = outs[i];
    if (o.explored_log == nullptr || o.record.trajectory.empty()) {
      throw Error("compare replay: episode " + std::to_string(i) + " has no explored log");
    }
    if (&o.truth != &outs.front().truth ||
        o.record.trajectory.front() != outs.front().record.trajectory.front()) {
      throw Error("compare replay: the episodes must share the map and the start");
    }
    episodes.push_back(replayEpisode(o, parameters[i]));
  }
  viewer::writeReplayHtml(path, outs.front().truth, coverableSet(outs.front()), episodes);
}

viz::Image renderSnapshot(const EpisodeOutput& out, std::int64_t step, bool overlay, int scale) {
  EpisodeReplay replay(out.truth, out.record.trajectory, out.sensor);
  replay.advanceTo(step);
  return render(out, replay, overlay, scale);
}

nlohmann::ordered_json recordToJson(const EpisodeRecord& r) {
  nlohmann::ordered_json j;
  j["success"] = r.success();
  j["status"] = toString(r.status);
  j["failure"] = r.failure;
  j["steps"] = r.steps;
  j["diagonal_steps"] = r.diagonal_steps;
  j["travel"] = r.travel();
  j["decisions"] = r.decisions;
  j["replans"] = r.replans;
  j["fallbacks"] = r.fallbacks;
  j["exhaustive_decisions"] = r.exhaustive;
  j["expansions"] = r.expansions;
  j["wall_time_s"] = r.wall_time_s;
  j["decision_time_s"] = r.decision_time_s;
  j["mean_decision_us"] = r.meanDecisionTimeUs();
  j["reachable_cells"] = r.reachable;
  j["coverable_cells"] = r.coverable;
  j["coverage"] = r.coverage();
  const char* names[] = {"steps_to_90", "steps_to_95", "steps_to_99", "steps_to_100"};
  for (std::size_t m = 0; m < r.steps_to.size(); ++m) {
    if (r.steps_to[m] < 0) {
      j[names[m]] = nullptr;
    } else {
      j[names[m]] = r.steps_to[m];
    }
  }
  j["coverage_curve"] = r.covered;
  return j;
}

std::vector<std::filesystem::path> writeEpisodeFiles(const std::filesystem::path& dir,
                                                     const EpisodeOutput& out,
                                                     const PictureOptions& pictures,
                                                     const nlohmann::ordered_json& parameters) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw Error("cannot create output folder " + dir.string() + ": " + ec.message());
  std::vector<std::filesystem::path> written;

  const auto csv = dir / "trajectory.csv";
  io::writeFileAtomically(csv, trajectoryCsv(out));
  written.push_back(csv);

  const int scale = pictures.scale > 0 ? pictures.scale : automaticScale(out.truth, 480);
  std::vector<std::pair<std::int64_t, std::string>> shots;
  for (const SnapshotSpec& spec : pictures.snapshots) {
    shots.emplace_back(resolveSnapshot(spec, out.record), spec.text);
  }
  std::stable_sort(shots.begin(), shots.end());
  {
    EpisodeReplay replay(out.truth, out.record.trajectory, out.sensor);
    for (const auto& [step, label] : shots) {
      replay.advanceTo(step);
      std::ostringstream name;
      name << "snapshot_" << label << "_step" << step << ".png";
      const auto path = dir / name.str();
      viz::writePng(path, render(out, replay, pictures.overlay, scale));
      written.push_back(path);
    }
  }

  if (pictures.gif) {
    const int gif_scale = pictures.scale > 0 ? pictures.scale : automaticScale(out.truth, 300);
    const std::int64_t every =
        pictures.gif_every > 0
            ? pictures.gif_every
            : std::max<std::int64_t>(1, (out.record.steps + 199) / 200);  // about 200 frames
    EpisodeReplay replay(out.truth, out.record.trajectory, out.sensor);
    const auto path = dir / "episode.gif";
    viz::Image first = render(out, replay, false, gif_scale);
    viz::GifWriter gif(path, first.width(), first.height());
    gif.addFrame(first, 8);
    for (std::int64_t s = every; s < out.record.steps; s += every) {
      replay.advanceTo(s);
      gif.addFrame(render(out, replay, false, gif_scale), 4);
    }
    replay.advanceTo(out.record.steps);
    gif.addFrame(render(out, replay, false, gif_scale), 300);
    gif.close();
    written.push_back(path);
  }

  if (pictures.replay && out.explored_log != nullptr && !out.record.trajectory.empty()) {
    const auto path = dir / "replay.html";
    const viewer::ReplayEpisode episode = replayEpisode(out, parameters);
    viewer::writeReplayHtml(path, out.truth, coverableSet(out), std::span(&episode, 1));
    written.push_back(path);
  }

  nlohmann::ordered_json summary = parameters;
  summary["result"] = recordToJson(out.record);
  const auto json = dir / "summary.json";
  io::writeFileAtomically(json, summary.dump(2) + "\n");
  written.push_back(json);
  return written;
}

}  // namespace scout::run
