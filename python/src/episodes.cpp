// scout.run_episode: one episode with every parameter of `scout run`, and the
// record it returns.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <cstring>

#include "scout/core/error.hpp"
#include "scout/io/map_file.hpp"
#include "scout/planner/planner_registry.hpp"
#include "scout/rollout/planner_factory.hpp"
#include "scout/run/episode_output.hpp"
#include "setup.hpp"

namespace scout::python {

namespace {

template <typename T>
bool take(py::dict& kwargs, const char* key, T& out) {
  if (!kwargs.contains(key)) return false;
  py::object value = kwargs[key];
  PyDict_DelItemString(kwargs.ptr(), key);
  if (value.is_none()) return false;
  try {
    out = value.cast<T>();
  } catch (const py::cast_error&) {
    throw py::type_error(std::string("parameter ") + key + ": wrong type " +
                         py::str(py::type::of(value)).cast<std::string>());
  }
  return true;
}

}  // namespace

std::string PlannerSetup::modelPath() const {
  if (file_model.model) return file_model.path;
  if (python_model) return python_model->name();
  return "";
}

int PlannerSetup::modelD() const {
  if (file_model.model) return file_model.d;
  if (python_model) return python_model->d();
  return 0;
}

std::unique_ptr<Planner> PlannerSetup::makePlanner(const OccupancyGrid& truth) const {
  return scout::makePlanner(config, episode.sensor,
                            PlannerResources{h3(), &truth, episode.done_unexplored});
}

void refuseUnknown(const py::dict& kwargs, const char* function, const char* accepted) {
  for (const auto item : kwargs) {
    throw py::type_error(std::string(function) + "() got an unexpected keyword argument '" +
                         py::str(item.first).cast<std::string>() + "' (accepted: " + accepted +
                         ")");
  }
}

std::shared_ptr<PlannerSetup> takePlannerSetup(const std::string& planner, std::uint64_t seed,
                                               py::dict& kwargs) {
  auto setup = std::make_shared<PlannerSetup>();
  run::RunParams& p = setup->params;
  p.planner = planner;
  p.seed = seed;
  std::uint64_t episode_seed = 0;
  if (take(kwargs, "episode_seed", episode_seed)) p.episode_seed = episode_seed;
  take(kwargs, "alpha", p.alpha);
  take(kwargs, "beta", p.beta);
  take(kwargs, "gamma", p.gamma);
  take(kwargs, "delta", p.delta);
  take(kwargs, "N", p.n);
  take(kwargs, "k", p.k);
  take(kwargs, "filter_mask", p.filter_mask);
  take(kwargs, "filter_combine", p.filter_combine);
  take(kwargs, "filter_set", p.filter_set);
  take(kwargs, "filter_counts", p.filter_counts);
  take(kwargs, "filter_compare", p.filter_compare);
  take(kwargs, "filter_reading", p.filter_reading);
  take(kwargs, "reference", p.reference);
  take(kwargs, "radius", p.radius);
  take(kwargs, "sensor", p.sensor);
  take(kwargs, "occlusion", p.occlusion);
  take(kwargs, "range", p.laser.range);
  take(kwargs, "fov", p.laser.fov);
  take(kwargs, "beams", p.laser.beams);
  take(kwargs, "range_noise", p.laser.range_noise);
  take(kwargs, "noise_seed", p.laser.noise_seed);
  take(kwargs, "connectivity", p.connectivity);
  take(kwargs, "replan", p.replan);
  take(kwargs, "max_steps", p.max_steps);
  take(kwargs, "with_nearest", p.with_nearest);
  take(kwargs, "done_unexplored", p.done_unexplored);
  take(kwargs, "no_model", p.no_model);
  take(kwargs, "state_size", p.state_size);
  take(kwargs, "base", p.lookahead.base);
  take(kwargs, "horizon", p.lookahead.horizon);
  take(kwargs, "rollout_seeds", p.lookahead.seeds);
  take(kwargs, "samples", p.lookahead.samples);
  take(kwargs, "prior", p.lookahead.prior);
  take(kwargs, "budget_ms", p.lookahead.budget_ms);
  take(kwargs, "rollout_threads", p.lookahead.threads);
  take(kwargs, "potential_scale", p.explore_lite.potential_scale);
  take(kwargs, "gain_scale", p.explore_lite.gain_scale);
  take(kwargs, "min_frontier_size", p.explore_lite.min_frontier_size);
  take(kwargs, "explore_resolution", p.explore_lite.resolution);
  py::object model = py::none();
  if (kwargs.contains("model")) {
    model = kwargs["model"];
    PyDict_DelItemString(kwargs.ptr(), "model");
  }
  const bool path_like = py::isinstance<py::str>(model) || py::hasattr(model, "__fspath__");
  if (path_like) p.model = py::str(py::module_::import("os").attr("fspath")(model));

  setup->episode = run::episodeParams(p);
  if (!model.is_none() && !path_like) {
    // A Python callable as H3; d defaults to the shipped model's 40.
    setup->python_model =
        std::make_unique<PythonFutureReturn>(model, p.state_size == 0 ? 40 : p.state_size);
  } else {
    setup->file_model = run::loadRunModel(p, {p.planner});
  }
  setup->config = run::plannerConfig(p, p.planner, setup->h3() != nullptr);
  return setup;
}

namespace {

/// What run_episode returns: the record, and what writing its files needs.
struct EpisodeResult {
  OccupancyGrid truth;
  EpisodeRecord record;
  run::TraceObserver trace;
  SensorModel sensor;
  Connectivity connectivity = Connectivity::Four;
  std::string planner;
  nlohmann::ordered_json parameters;

  [[nodiscard]] nlohmann::ordered_json summary() const {
    nlohmann::ordered_json s = parameters;
    s["result"] = run::recordToJson(record);
    return s;
  }
  std::vector<std::filesystem::path> write(const std::filesystem::path& dir,
                                           const run::PictureOptions& pictures) const {
    const run::EpisodeOutput out{truth,          record, trace.decisions,
                                 trace.explored, sensor, &trace.explored_log,
                                 connectivity,   planner};
    return run::writeEpisodeFiles(dir, out, pictures, parameters);
  }
};

py::object jsonToPython(const nlohmann::ordered_json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}

py::object milestone(const EpisodeRecord& r, std::size_t m) {
  return r.steps_to[m] < 0 ? py::object(py::none()) : py::object(py::int_(r.steps_to[m]));
}

run::PictureOptions takePictures(py::dict& kwargs) {
  std::string snapshots = "0,c25,c50,c75,end";
  bool overlay = true;
  int scale = 0;
  bool gif = true;
  int gif_every = 0;
  bool replay = true;
  take(kwargs, "snapshots", snapshots);
  take(kwargs, "overlay", overlay);
  take(kwargs, "scale", scale);
  take(kwargs, "gif", gif);
  take(kwargs, "gif_every", gif_every);
  take(kwargs, "replay", replay);
  run::PictureOptions pictures = run::pictureOptions(snapshots, overlay, scale, gif, gif_every);
  pictures.replay = replay;
  return pictures;
}

constexpr const char* kRunParameters =
    "episode_seed, alpha, beta, gamma, delta, N, k, filter_mask, filter_combine, filter_set, "
    "filter_counts, filter_compare, filter_reading, reference, radius, sensor, "
    "occlusion, range, fov, beams, range_noise, noise_seed, connectivity, replan, max_steps, "
    "done_unexplored, with_nearest, model, no_model, state_size, base, horizon, "
    "rollout_seeds, samples, prior, budget_ms, rollout_threads, potential_scale, gain_scale, "
    "min_frontier_size, explore_resolution, out, snapshots, overlay, scale, "
    "gif, gif_every, replay";

}  // namespace

void initEpisodes(py::module_& m) {
  py::class_<EpisodeResult, std::shared_ptr<EpisodeResult>>(
      m, "EpisodeRecord",
      "The record of one episode: the fields of `scout run`'s summary.json, with the\n"
      "trajectory and the coverage curve as numpy arrays (copies).")
      .def_property_readonly("success", [](const EpisodeResult& r) { return r.record.success(); })
      .def_property_readonly(
          "failure", [](const EpisodeResult& r) { return r.record.failure; },
          "Why the episode failed ('' on success).")
      .def_property_readonly(
          "steps", [](const EpisodeResult& r) { return r.record.steps; }, "Steps taken [steps].")
      .def_property_readonly(
          "diagonal_steps", [](const EpisodeResult& r) { return r.record.diagonal_steps; },
          "Of the steps, the diagonal ones (8-connected motion).")
      .def_property_readonly(
          "travel", [](const EpisodeResult& r) { return r.record.travel(); },
          "Travel distance [cells]: 1 per straight step, sqrt(2) per diagonal one.")
      .def_property_readonly("decisions", [](const EpisodeResult& r) { return r.record.decisions; })
      .def_property_readonly(
          "replans", [](const EpisodeResult& r) { return r.record.replans; },
          "Paths abandoned because the next cell was occupied.")
      .def_property_readonly("fallbacks", [](const EpisodeResult& r) { return r.record.fallbacks; })
      .def_property_readonly("exhaustive_decisions",
                             [](const EpisodeResult& r) { return r.record.exhaustive; })
      .def_property_readonly(
          "expansions", [](const EpisodeResult& r) { return r.record.expansions; },
          "Search nodes expanded, all decisions.")
      .def_property_readonly(
          "wall_time_s", [](const EpisodeResult& r) { return r.record.wall_time_s; },
          "Episode wall time [s].")
      .def_property_readonly(
          "decision_time_s", [](const EpisodeResult& r) { return r.record.decision_time_s; },
          "Time inside the planner's decisions [s].")
      .def_property_readonly(
          "mean_decision_us", [](const EpisodeResult& r) { return r.record.meanDecisionTimeUs(); },
          "Mean decision time [us].")
      .def_property_readonly(
          "reachable_cells", [](const EpisodeResult& r) { return r.record.reachable; },
          "|R| [cells].")
      .def_property_readonly(
          "coverable_cells", [](const EpisodeResult& r) { return r.record.coverable; },
          "|C| [cells].")
      .def_property_readonly(
          "coverage", [](const EpisodeResult& r) { return r.record.coverage(); },
          "Explored fraction of C at the end (0 .. 1).")
      .def_property_readonly(
          "steps_to_90", [](const EpisodeResult& r) { return milestone(r.record, 0); },
          "First step reaching 90 % of C [steps], None if never.")
      .def_property_readonly("steps_to_95",
                             [](const EpisodeResult& r) { return milestone(r.record, 1); })
      .def_property_readonly("steps_to_99",
                             [](const EpisodeResult& r) { return milestone(r.record, 2); })
      .def_property_readonly("steps_to_100",
                             [](const EpisodeResult& r) { return milestone(r.record, 3); })
      .def_property_readonly(
          "coverage_curve",
          [](const EpisodeResult& r) {
            py::array_t<std::uint32_t> out(static_cast<py::ssize_t>(r.record.covered.size()));
            std::memcpy(out.mutable_data(), r.record.covered.data(),
                        r.record.covered.size() * sizeof(std::uint32_t));
            return out;
          },
          "Explored cells of C after each step, uint32 [steps + 1] (index 0: after the\n"
          "first scan) [cells].")
      .def_property_readonly(
          "trajectory", [](const EpisodeResult& r) { return cellsArray(r.record.trajectory); },
          "Agent cells, int32 [steps + 1, 2], columns x, y; row 0 is the start.")
      .def_property_readonly(
          "parameters", [](const EpisodeResult& r) { return jsonToPython(r.parameters); },
          "The parameters part of summary.json (map, start, planner, sensor, ...).")
      .def(
          "summary", [](const EpisodeResult& r) { return jsonToPython(r.summary()); },
          "summary.json as a dict: the parameters and 'result'.")
      .def(
          "write",
          [](const EpisodeResult& r, const std::filesystem::path& out, py::kwargs kwargs) {
            py::dict rest(kwargs);
            const run::PictureOptions pictures = takePictures(rest);
            refuseUnknown(rest, "write", "snapshots, overlay, scale, gif, gif_every, replay");
            py::gil_scoped_release release;
            return r.write(out, pictures);
          },
          py::arg("out"),
          "Writes the files of `scout run --out`: summary.json, trajectory.csv, PNG\n"
          "snapshots, episode.gif and replay.html (the browser replay, docs/viewer.md).\n"
          "Keywords: snapshots ('0,c25,c50,c75,end'), overlay (True), scale [pixels\n"
          "per cell] (0: automatic), gif (True), gif_every [steps] (0: about 200\n"
          "frames), replay (True). Returns the paths written.")
      .def("__repr__", [](const EpisodeResult& r) {
        return "<scout.EpisodeRecord " + std::string(r.record.success() ? "success" : "FAILED") +
               ", steps " + std::to_string(r.record.steps) + ", decisions " +
               std::to_string(r.record.decisions) + ">";
      });

  m.def(
      "run_episode",
      [](const py::handle& grid, const py::object& start, const std::string& planner,
         std::uint64_t seed, py::kwargs kwargs) {
        py::dict rest(kwargs);
        auto result = std::make_shared<EpisodeResult>();
        result->truth = io::toTruth(gridFromArray(grid, "grid", true));
        std::optional<Cell> given;
        if (!start.is_none()) given = cellFromObject(start, "start");
        std::optional<std::filesystem::path> out;
        if (rest.contains("out")) {
          py::object o = rest["out"];
          PyDict_DelItemString(rest.ptr(), "out");
          if (!o.is_none()) out = o.cast<std::filesystem::path>();
        }
        const run::PictureOptions pictures = takePictures(rest);
        const auto setup = takePlannerSetup(planner, seed, rest);
        refuseUnknown(rest, "run_episode", kRunParameters);
        const Cell start_cell = run::runStart(result->truth, given, seed);
        result->sensor = setup->episode.sensor;
        result->connectivity = setup->episode.connectivity;
        result->planner = setup->config.name;
        nlohmann::ordered_json map_json;
        map_json["source"] = "numpy array";
        result->parameters = run::runParametersJson(
            map_json, setup->params, result->truth, start_cell,
            run::startRule(given.has_value(), false), setup->episode,
            run::plannerJson(setup->config, setup->modelPath(), setup->modelD()));
        auto planner_object = setup->makePlanner(result->truth);
        {
          py::gil_scoped_release release;
          InterruptObserver observer(&result->trace);
          result->record =
              runEpisode(result->truth, start_cell, *planner_object, setup->episode, &observer);
          if (out) result->write(*out, pictures);
        }
        return result;
      },
      py::arg("grid"), py::arg("start") = py::none(), py::arg("planner") = "paper",
      py::arg("seed") = 1,
      "Runs one episode, as `scout run` does, on a (height, width) uint8 map (1 free,\n"
      "2 occupied; 0 unknown reads as occupied).\n\n"
      "start: (x, y) [cells], default the start-cell rule with `seed`.\n"
      "planner: paper, cost-utility, max-gain, nearest, explore-lite, bound, rollout or learned.\n"
      "seed: the map seed: start cell and, unless episode_seed, frontier sampling.\n"
      "Keywords (scout run's options): episode_seed, alpha, beta, gamma, delta (weights),\n"
      "N, k (frontier points per decision, of which the nearest k), the H4 reading\n"
      "(filter_mask, filter_combine, filter_set, filter_counts, filter_compare, or all\n"
      "five as filter_reading 'temp.any.larger.explored.ge'), reference, radius [cells], sensor "
      "('square' | 'circle' | 'laser'),\n"
      "occlusion, the laser's range [cells], fov [degrees], beams, range_noise [cells]\n"
      "and noise_seed, connectivity (4 | 8), replan ('follow' | 'receding'), max_steps\n"
      "[steps] (0: 20 W H), model (a model file, or a callable float32 [n, 2, 50, 50]\n"
      "-> [n]; paper then defaults to gamma 1), no_model, state_size d [cells] (0: the\n"
      "card's; 40 for a callable), out (folder for summary.json, trajectory.csv, PNGs\n"
      "the GIF and replay.html), snapshots, overlay, scale, gif, gif_every, replay;\n"
      "for bound / rollout:\n"
      "base, horizon [steps], rollout_seeds, samples, prior, budget_ms [ms],\n"
      "rollout_threads; for explore-lite: potential_scale, gain_scale,\n"
      "min_frontier_size [m], explore_resolution [m / cell].\n"
      "Releases the GIL while it runs; Ctrl-C raises KeyboardInterrupt within 50 ms\n"
      "of a step. Raises ValueError with the CLI's message for a bad parameter.");
}

}  // namespace scout::python
