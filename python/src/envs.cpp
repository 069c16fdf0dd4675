// The environments' C++ side: _EnvCore (one episode driven action by action)
// and _VectorCore (K of them stepped in C++ threads with the GIL released).
// The gymnasium-style classes around them are python/scout/env.py.
#include <pybind11/stl.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <exception>
#include <functional>
#include <numeric>
#include <optional>
#include <thread>

#include "scout/core/error.hpp"
#include "scout/core/worker_pool.hpp"
#include "scout/episode/stepper.hpp"
#include "scout/io/map_file.hpp"
#include "scout/rollout/planner_factory.hpp"
#include "scout/run/map_request.hpp"
#include "setup.hpp"

namespace scout::python {

namespace {

using Clock = std::chrono::steady_clock;

/// Features of one candidate row: x, y [cells], H1 [cells], H2 [steps],
/// H3, H4, path length [steps], reachable (1; 0 for padding rows), score.
constexpr int kFeatures = 9;

struct EnvOptions {
  bool target_actions = false;   ///< actions are target cells, not candidate indices
  bool coverage_reward = false;  ///< reward = newly covered cells - step_cost * steps
  double step_cost = 1.0;
  int max_candidates = 15;  ///< rows of the candidate table (the action count N)
};

/// One environment: a map source, a planner and an EpisodeStepper.
class EnvCore {
 public:
  EnvCore(std::optional<OccupancyGrid> grid, run::MapRequest map,
          std::shared_ptr<PlannerSetup> setup, EnvOptions options)
      : grid_(std::move(grid)), map_(std::move(map)), setup_(std::move(setup)), options_(options) {
    if (grid_) {
      width_ = grid_->width();
      height_ = grid_->height();
    } else {
      const MapGeneratorParams params = run::toGeneratorParams(map_);
      std::visit(
          [this](const auto& p) {
            width_ = p.width;
            height_ = p.height;
          },
          params);
    }
  }

  /// Starts the episode of `seed`: the map (generated from the seed unless the
  /// environment has a fixed grid), the start-cell rule and the frontier
  /// sampling all use it, as run_episode(grid, seed=seed) does.
  void reset(std::uint64_t seed) {
    const auto t0 = Clock::now();
    seed_ = seed;
    run::RunParams params = setup_->params;
    params.seed = seed;
    EpisodeParams episode = setup_->episode;
    episode.seed = params.episode_seed.value_or(seed);
    stepper_.reset();
    planner_.reset();
    truth_ = grid_ ? *grid_ : generateMap(run::toGeneratorParams(map_), seed);
    if (truth_.width() != width_ || truth_.height() != height_) {
      throw Error("the generated map has another size than the environment's");
    }
    const Cell start = run::runStart(truth_, start_, seed);
    planner_ = setup_->makePlanner(truth_);
    stepper_ = std::make_unique<EpisodeStepper>(truth_, start, *planner_, episode);
    reward_ = 0;
    invalid_ = false;
    action_capped_ = false;
    taken_ = 0;
    actions_ = 0;
    prepare();
    cpp_s_ += std::chrono::duration<double>(Clock::now() - t0).count();
  }

  /// Acts; `action` is a candidate row, or (x, y) in target mode.
  void step(std::int64_t index, Cell target) {
    if (!stepper_) throw Error("step() before reset()");
    if (stepper_->done()) throw Error("step() after the episode ended: call reset()");
    const auto t0 = Clock::now();
    const std::size_t covered_before = stepper_->covered();
    ++actions_;
    std::int64_t steps = -1;
    if (options_.target_actions) {
      steps = stepper_->goTo(target);
    } else if (index >= 0 && static_cast<std::size_t>(index) < shown_.size()) {
      steps = stepper_->follow(shown_[static_cast<std::size_t>(index)]);
    }
    invalid_ = steps < 0;
    taken_ = std::max<std::int64_t>(steps, 0);
    const double cost = static_cast<double>(invalid_ ? 1 : taken_);
    reward_ = options_.coverage_reward ? static_cast<double>(stepper_->covered() - covered_before) -
                                             options_.step_cost * cost
                                       : -cost;
    // A policy that only ever makes invalid moves still ends: actions are
    // capped like steps.
    if (!stepper_->done() && actions_ >= cap()) action_capped_ = true;
    prepare();
    cpp_s_ += std::chrono::duration<double>(Clock::now() - t0).count();
  }

  [[nodiscard]] bool terminated() const {
    return stepper_ && stepper_->done() && !stepper_->capped();
  }
  [[nodiscard]] bool truncated() const {
    return stepper_ && ((stepper_->done() && stepper_->capped()) || action_capped_);
  }
  [[nodiscard]] bool finished() const { return terminated() || truncated(); }

  /// Observation pieces, written into caller-provided buffers.
  void writeMask(std::uint8_t* out) const {
    std::memcpy(out, stepper_->belief().mask().data(), stepper_->belief().mask().size());
  }
  void writeMap(std::uint8_t* out) const {
    std::memcpy(out, stepper_->belief().map().data(), stepper_->belief().map().size());
  }
  void writeCandidates(float* out) const {
    std::fill(out, out + static_cast<std::size_t>(options_.max_candidates) * kFeatures, 0.0f);
    if (finished()) return;
    const Decision& d = stepper_->decision();
    for (std::size_t row = 0; row < shown_.size(); ++row) {
      const Candidate& c = d.candidates[shown_[row]];
      float* f = out + row * kFeatures;
      f[0] = static_cast<float>(c.point.x);
      f[1] = static_cast<float>(c.point.y);
      f[2] = static_cast<float>(c.h1);
      f[3] = static_cast<float>(c.h2);
      f[4] = static_cast<float>(c.h3);
      f[5] = static_cast<float>(c.h4);
      f[6] = static_cast<float>(c.path.size());
      f[7] = c.reachable ? 1.0f : 0.0f;
      f[8] = static_cast<float>(c.score);
    }
  }

  [[nodiscard]] Cell agent() const { return stepper_->agent(); }
  [[nodiscard]] int best() const { return best_; }
  [[nodiscard]] std::size_t shownCount() const { return shown_.size(); }
  [[nodiscard]] double reward() const { return reward_; }
  [[nodiscard]] bool invalid() const { return invalid_; }
  [[nodiscard]] std::int64_t taken() const { return taken_; }
  [[nodiscard]] std::uint64_t seed() const { return seed_; }
  [[nodiscard]] const EpisodeStepper& stepper() const { return *stepper_; }
  [[nodiscard]] int width() const { return width_; }
  [[nodiscard]] int height() const { return height_; }
  [[nodiscard]] const EnvOptions& options() const { return options_; }
  [[nodiscard]] double cppSeconds() const { return cpp_s_; }
  [[nodiscard]] double decisionSeconds() const {
    return stepper_ ? stepper_->record().decision_time_s : 0;
  }
  void setStart(std::optional<Cell> start) { start_ = start; }

 private:
  [[nodiscard]] std::int64_t cap() const {
    return stepCap(setup_->episode.max_steps, width_, height_);
  }

  // Runs the next decision (the observation's candidates) unless the episode
  // is over, and picks the rows shown: all candidates, or when an exhaustive
  // decision has more than max_candidates, the best-scoring ones in their order.
  void prepare() {
    shown_.clear();
    best_ = -1;
    if (stepper_->done() || action_capped_) return;
    const Decision& d = stepper_->decide();
    if (stepper_->done()) return;
    const std::size_t n = d.candidates.size();
    shown_.resize(n);
    std::iota(shown_.begin(), shown_.end(), std::size_t{0});
    const auto limit = static_cast<std::size_t>(options_.max_candidates);
    if (n > limit) {
      std::stable_sort(shown_.begin(), shown_.end(), [&d](std::size_t a, std::size_t b) {
        return d.candidates[a].score > d.candidates[b].score;
      });
      shown_.resize(limit);
      std::sort(shown_.begin(), shown_.end());
    }
    for (std::size_t row = 0; row < shown_.size(); ++row) {
      if (static_cast<int>(shown_[row]) == d.chosen) best_ = static_cast<int>(row);
    }
  }

  std::optional<OccupancyGrid> grid_;
  run::MapRequest map_;
  std::shared_ptr<PlannerSetup> setup_;
  EnvOptions options_;
  int width_ = 0;
  int height_ = 0;
  std::optional<Cell> start_;
  OccupancyGrid truth_;  // the episode's map; the planner and the stepper look at it
  std::unique_ptr<Planner> planner_;
  std::unique_ptr<EpisodeStepper> stepper_;
  std::vector<std::size_t> shown_;
  int best_ = -1;
  double reward_ = 0;
  bool invalid_ = false;
  bool action_capped_ = false;
  std::int64_t taken_ = 0;
  std::int64_t actions_ = 0;
  std::uint64_t seed_ = 0;
  double cpp_s_ = 0;
};

EnvOptions takeEnvOptions(py::dict& kwargs, const std::shared_ptr<PlannerSetup>& setup) {
  EnvOptions o;
  std::string action = "candidate";
  std::string reward = "steps";
  if (kwargs.contains("action")) {
    action = py::str(kwargs["action"]);
    PyDict_DelItemString(kwargs.ptr(), "action");
  }
  if (kwargs.contains("reward")) {
    reward = py::str(kwargs["reward"]);
    PyDict_DelItemString(kwargs.ptr(), "reward");
  }
  if (kwargs.contains("step_cost")) {
    o.step_cost = kwargs["step_cost"].cast<double>();
    PyDict_DelItemString(kwargs.ptr(), "step_cost");
  }
  // A look-ahead planner's candidates are its base policy's.
  o.max_candidates = setup->config.singleCandidate() ? 1 : setup->config.frontier.sampling.n;
  if (kwargs.contains("max_candidates")) {
    o.max_candidates = kwargs["max_candidates"].cast<int>();
    PyDict_DelItemString(kwargs.ptr(), "max_candidates");
  }
  if (action != "candidate" && action != "target") {
    throw ParameterError("action", action, "one of: candidate, target");
  }
  if (reward != "steps" && reward != "coverage") {
    throw ParameterError("reward", reward, "one of: steps, coverage");
  }
  requireInRange("step_cost", o.step_cost, 0.0, 1e6);
  requireInRange("max_candidates", o.max_candidates, 1, 4096);
  o.target_actions = action == "target";
  o.coverage_reward = reward == "coverage";
  return o;
}

run::MapRequest takeMapRequest(py::dict& kwargs) {
  run::MapRequest r;
  const auto takeInt = [&kwargs](const char* key, int& out) {
    if (!kwargs.contains(key)) return;
    out = kwargs[key].cast<int>();
    PyDict_DelItemString(kwargs.ptr(), key);
  };
  const auto takeDouble = [&kwargs](const char* key, double& out) {
    if (!kwargs.contains(key)) return;
    out = kwargs[key].cast<double>();
    PyDict_DelItemString(kwargs.ptr(), key);
  };
  if (kwargs.contains("generator")) {
    r.generator = py::str(kwargs["generator"]);
    PyDict_DelItemString(kwargs.ptr(), "generator");
  }
  takeInt("size", r.size);
  takeInt("width", r.width);
  takeInt("height", r.height);
  takeDouble("density", r.density);
  takeDouble("density_min", r.density_min);
  takeDouble("density_max", r.density_max);
  takeInt("max_obstacle", r.max_obstacle_size);
  takeInt("min_room", r.rooms.min_room_size);
  takeInt("max_room", r.rooms.max_room_size);
  takeInt("door", r.rooms.door_width);
  takeInt("corridor", r.maze.corridor_width);
  takeInt("wall", r.maze.wall_thickness);
  takeDouble("loops", r.maze.loop_fraction);
  takeInt("fp_corridor", r.floorplan.corridor_width);
  takeInt("fp_min_room", r.floorplan.min_room_size);
  takeInt("fp_max_room", r.floorplan.max_room_size);
  takeInt("fp_door", r.floorplan.door_width);
  takeInt("fp_notches", r.floorplan.notches);
  takeDouble("fp_notch_size", r.floorplan.notch_size);
  takeDouble("furniture", r.floorplan.furniture);
  // Validate now rather than at the first reset.
  const MapGeneratorParams params = run::toGeneratorParams(r);
  std::visit([](const auto& p) { p.validate(); }, params);
  return r;
}

constexpr const char* kEnvParameters =
    "grid, start, planner, generator, size, width, height, density, density_min, density_max, "
    "max_obstacle, min_room, max_room, door, corridor, wall, loops, fp_corridor, fp_min_room, "
    "fp_max_room, fp_door, fp_notches, fp_notch_size, furniture, action, reward, step_cost, "
    "max_candidates, and run_episode's planner keywords";

std::unique_ptr<EnvCore> makeEnv(const py::object& grid, const py::object& start,
                                 const std::string& planner, py::dict kwargs) {
  std::optional<OccupancyGrid> truth;
  if (!grid.is_none()) truth = io::toTruth(gridFromArray(grid, "grid", true));
  const run::MapRequest map = takeMapRequest(kwargs);
  auto setup = takePlannerSetup(planner, 1, kwargs);
  const EnvOptions options = takeEnvOptions(kwargs, setup);
  refuseUnknown(kwargs, "ExplorationEnv", kEnvParameters);
  auto env = std::make_unique<EnvCore>(std::move(truth), map, std::move(setup), options);
  if (!start.is_none()) env->setStart(cellFromObject(start, "start"));
  return env;
}

py::dict singleObservation(const EnvCore& env) {
  py::dict obs;
  CellArray mask({env.height(), env.width()});
  CellArray map({env.height(), env.width()});
  env.writeMask(mask.mutable_data());
  env.writeMap(map.mutable_data());
  py::array_t<float> candidates({env.options().max_candidates, kFeatures});
  env.writeCandidates(candidates.mutable_data());
  py::array_t<std::int32_t> agent(2);
  agent.mutable_data()[0] = env.agent().x;
  agent.mutable_data()[1] = env.agent().y;
  obs["mask"] = mask;
  obs["map"] = map;
  obs["agent"] = agent;
  obs["candidates"] = candidates;
  return obs;
}

py::dict info(const EnvCore& env) {
  py::dict d;
  const EpisodeStepper& s = env.stepper();
  d["seed"] = env.seed();
  d["best"] = env.best();
  d["candidates"] = env.shownCount();
  d["steps"] = s.record().steps;
  d["steps_taken"] = env.taken();
  d["decisions"] = s.record().decisions;
  d["covered"] = s.covered();
  d["coverable"] = s.coverable();
  d["coverage"] = s.coverable() == 0
                      ? 1.0
                      : static_cast<double>(s.covered()) / static_cast<double>(s.coverable());
  d["invalid_action"] = env.invalid();
  d["success"] = s.done() && s.success();
  d["failure"] = s.record().failure;
  return d;
}

void stepOne(EnvCore& env, const py::handle& action) {
  if (env.options().target_actions) {
    const Cell target = cellFromObject(action, "action");
    py::gil_scoped_release release;
    env.step(-1, target);
  } else {
    const auto index = action.cast<std::int64_t>();
    py::gil_scoped_release release;
    env.step(index, {});
  }
}

/// K environments with seeds base + i, base + i + K, ...: environment i's j-th
/// episode has seed base + i + j K, and with the same seed an episode is the
/// same whatever K and the thread count.
class VectorCore {
 public:
  VectorCore(int k, std::uint64_t base, int threads, const py::object& grid,
             const py::object& start, const std::string& planner, const py::dict& kwargs)
      : base_(base) {
    requireInRange("num_envs", k, 1, 4096);
    if (threads <= 0) threads = static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
    requireInRange("threads", threads, 1, 256);
    for (int i = 0; i < k; ++i)
      envs_.push_back(makeEnv(grid, start, planner, py::dict(kwargs.attr("copy")())));
    threads = std::min(threads, k);
    if (threads > 1) pool_ = std::make_unique<PersistentWorkers>(static_cast<std::size_t>(threads));
    next_seed_.resize(static_cast<std::size_t>(k));
  }

  [[nodiscard]] std::size_t size() const { return envs_.size(); }
  [[nodiscard]] const EnvCore& env(std::size_t i) const { return *envs_.at(i); }

  void reset(std::uint64_t base) {
    base_ = base;
    for (std::size_t i = 0; i < envs_.size(); ++i) next_seed_[i] = base + i;
    forEach([this](std::size_t i) { resetEnv(i); });
  }

  /// Steps every environment; one that finishes is reset to its next seed
  /// (its final state is in the returned finals). Actions: [K] candidate
  /// rows, or [K, 2] target cells.
  std::vector<std::optional<py::dict>> step(const py::handle& actions) {
    const std::size_t k = envs_.size();
    std::vector<std::int64_t> index(k, -1);
    std::vector<Cell> target(k);
    const auto a =
        py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(actions);
    const bool targets = envs_.front()->options().target_actions;
    if (!a ||
        (targets ? !(a.ndim() == 2 && a.shape(0) == static_cast<py::ssize_t>(k) && a.shape(1) == 2)
                 : !(a.ndim() == 1 && a.shape(0) == static_cast<py::ssize_t>(k)))) {
      PyErr_Clear();
      throw py::value_error(
          std::string("actions: expected an integer array of shape ") +
          (targets ? "(num_envs, 2) of target cells (x, y)" : "(num_envs,) of candidate rows") +
          ", num_envs = " + std::to_string(k));
    }
    for (std::size_t i = 0; i < k; ++i) {
      if (targets) {
        target[i] = {static_cast<int>(a.at(static_cast<py::ssize_t>(i), 0)),
                     static_cast<int>(a.at(static_cast<py::ssize_t>(i), 1))};
      } else {
        index[i] = a.at(static_cast<py::ssize_t>(i));
      }
    }
    std::vector<char> finished(k, 0);
    {
      py::gil_scoped_release release;
      forEach([&](std::size_t i) {
        envs_[i]->step(index[i], target[i]);
        finished[i] = envs_[i]->finished();
      });
    }
    std::vector<std::optional<py::dict>> finals(k);
    for (std::size_t i = 0; i < k; ++i) {
      if (finished[i]) {
        py::dict d = info(*envs_[i]);
        d["reward"] = envs_[i]->reward();
        d["terminated"] = envs_[i]->terminated();
        d["truncated"] = envs_[i]->truncated();
        d["trajectory"] = cellsArray(envs_[i]->stepper().record().trajectory);
        finals[i] = d;
      }
    }
    rewards_.assign(k, 0);
    terminated_.assign(k, 0);
    truncated_.assign(k, 0);
    for (std::size_t i = 0; i < k; ++i) {
      rewards_[i] = envs_[i]->reward();
      terminated_[i] = envs_[i]->terminated();
      truncated_[i] = envs_[i]->truncated();
    }
    {
      py::gil_scoped_release release;
      forEach([&](std::size_t i) {
        if (finished[i]) resetEnv(i);
      });
    }
    return finals;
  }

  py::dict observation() const {
    const auto k = static_cast<py::ssize_t>(envs_.size());
    const EnvCore& e0 = *envs_.front();
    CellArray mask({k, py::ssize_t{e0.height()}, py::ssize_t{e0.width()}});
    CellArray map({k, py::ssize_t{e0.height()}, py::ssize_t{e0.width()}});
    py::array_t<float> candidates(
        {k, py::ssize_t{e0.options().max_candidates}, py::ssize_t{kFeatures}});
    py::array_t<std::int32_t> agent({k, py::ssize_t{2}});
    const std::size_t cells = static_cast<std::size_t>(e0.width()) * e0.height();
    const std::size_t rows = static_cast<std::size_t>(e0.options().max_candidates) * kFeatures;
    for (std::size_t i = 0; i < envs_.size(); ++i) {
      envs_[i]->writeMask(mask.mutable_data() + i * cells);
      envs_[i]->writeMap(map.mutable_data() + i * cells);
      envs_[i]->writeCandidates(candidates.mutable_data() + i * rows);
      agent.mutable_data()[2 * i] = envs_[i]->agent().x;
      agent.mutable_data()[2 * i + 1] = envs_[i]->agent().y;
    }
    py::dict obs;
    obs["mask"] = mask;
    obs["map"] = map;
    obs["agent"] = agent;
    obs["candidates"] = candidates;
    return obs;
  }

  py::dict infos() const {
    const std::size_t k = envs_.size();
    py::array_t<std::int64_t> best(static_cast<py::ssize_t>(k));
    py::array_t<std::int64_t> count(static_cast<py::ssize_t>(k));
    py::array_t<std::uint64_t> seed(static_cast<py::ssize_t>(k));
    py::array_t<std::int64_t> steps(static_cast<py::ssize_t>(k));
    for (std::size_t i = 0; i < k; ++i) {
      best.mutable_data()[i] = envs_[i]->best();
      count.mutable_data()[i] = static_cast<std::int64_t>(envs_[i]->shownCount());
      seed.mutable_data()[i] = envs_[i]->seed();
      steps.mutable_data()[i] = envs_[i]->stepper().record().steps;
    }
    py::dict d;
    d["best"] = best;
    d["candidates"] = count;
    d["seed"] = seed;
    d["steps"] = steps;
    return d;
  }

  [[nodiscard]] const std::vector<double>& rewards() const { return rewards_; }
  [[nodiscard]] const std::vector<char>& terminated() const { return terminated_; }
  [[nodiscard]] const std::vector<char>& truncated() const { return truncated_; }
  [[nodiscard]] double cppSeconds() const {
    double s = 0;
    for (const auto& e : envs_) s += e->cppSeconds();
    return s;
  }

 private:
  void resetEnv(std::size_t i) {
    envs_[i]->reset(next_seed_[i]);
    next_seed_[i] += envs_.size();
  }
  template <typename Fn>
  void forEach(const Fn& fn) {
    if (pool_) {
      pool_->run(envs_.size(), fn);
    } else {
      for (std::size_t i = 0; i < envs_.size(); ++i) fn(i);
    }
  }

  std::vector<std::unique_ptr<EnvCore>> envs_;
  std::unique_ptr<PersistentWorkers> pool_;  // core/worker_pool.hpp
  std::vector<std::uint64_t> next_seed_;
  std::uint64_t base_;
  std::vector<double> rewards_;
  std::vector<char> terminated_;
  std::vector<char> truncated_;
};

}  // namespace

void initEnvs(py::module_& m) {
  py::class_<EnvCore>(m, "_EnvCore", "C++ side of scout.ExplorationEnv (see env.py).")
      .def(py::init([](const py::object& grid, const py::object& start, const std::string& planner,
                       py::kwargs kwargs) {
             return makeEnv(grid, start, planner, py::dict(kwargs.attr("copy")()));
           }),
           py::arg("grid") = py::none(), py::arg("start") = py::none(),
           py::arg("planner") = "paper")
      .def("reset",
           [](EnvCore& env, std::uint64_t seed) {
             py::gil_scoped_release release;
             env.reset(seed);
           })
      .def("step", &stepOne)
      .def(
          "step_result",
          [](EnvCore& env, const py::handle& action) {
            stepOne(env, action);
            return py::make_tuple(singleObservation(env), env.reward(), env.terminated(),
                                  env.truncated(), info(env));
          },
          "step(), then (obs, reward, terminated, truncated, info) in one call.")
      .def(
          "reset_result",
          [](EnvCore& env, std::uint64_t seed) {
            {
              py::gil_scoped_release release;
              env.reset(seed);
            }
            return py::make_tuple(singleObservation(env), info(env));
          },
          "reset(seed), then (obs, info) in one call.")
      .def("observation", &singleObservation)
      .def("info", &info)
      .def_property_readonly("reward", &EnvCore::reward)
      .def_property_readonly("terminated", &EnvCore::terminated)
      .def_property_readonly("truncated", &EnvCore::truncated)
      .def_property_readonly("width", &EnvCore::width)
      .def_property_readonly("height", &EnvCore::height)
      .def_property_readonly("max_candidates",
                             [](const EnvCore& e) { return e.options().max_candidates; })
      .def_property_readonly("target_actions",
                             [](const EnvCore& e) { return e.options().target_actions; })
      .def_property_readonly("cpp_time_s", &EnvCore::cppSeconds,
                             "Time spent in C++ reset / step calls [s], summed.")
      .def_property_readonly("decision_time_s", &EnvCore::decisionSeconds,
                             "Time inside the planner's decisions this episode [s].")
      .def_property_readonly("trajectory", [](const EnvCore& e) {
        return cellsArray(e.stepper().record().trajectory);
      });

  py::class_<VectorCore>(m, "_VectorCore", "C++ side of scout.VectorEnv (see env.py).")
      .def(py::init([](int k, std::uint64_t seed, int threads, const py::object& grid,
                       const py::object& start, const std::string& planner, py::kwargs kwargs) {
             return std::make_unique<VectorCore>(k, seed, threads, grid, start, planner,
                                                 py::dict(kwargs));
           }),
           py::arg("num_envs"), py::arg("seed") = 1, py::arg("threads") = 0,
           py::arg("grid") = py::none(), py::arg("start") = py::none(),
           py::arg("planner") = "paper")
      .def("reset",
           [](VectorCore& v, std::uint64_t seed) {
             py::gil_scoped_release release;
             v.reset(seed);
           })
      .def("step",
           [](VectorCore& v, const py::handle& actions) {
             std::vector<std::optional<py::dict>> finals = v.step(actions);
             const auto k = static_cast<py::ssize_t>(v.size());
             py::array_t<double> reward(k);
             py::array_t<bool> terminated(k);
             py::array_t<bool> truncated(k);
             for (py::ssize_t i = 0; i < k; ++i) {
               reward.mutable_data()[i] = v.rewards()[static_cast<std::size_t>(i)];
               terminated.mutable_data()[i] = v.terminated()[static_cast<std::size_t>(i)] != 0;
               truncated.mutable_data()[i] = v.truncated()[static_cast<std::size_t>(i)] != 0;
             }
             py::list final_info;
             for (auto& f : finals) {
               if (f) {
                 final_info.append(*f);
               } else {
                 final_info.append(py::none());
               }
             }
             return py::make_tuple(reward, terminated, truncated, final_info);
           })
      .def("observation", &VectorCore::observation)
      .def("infos", &VectorCore::infos)
      .def_property_readonly("num_envs", &VectorCore::size)
      .def_property_readonly("width", [](const VectorCore& v) { return v.env(0).width(); })
      .def_property_readonly("height", [](const VectorCore& v) { return v.env(0).height(); })
      .def_property_readonly("max_candidates",
                             [](const VectorCore& v) { return v.env(0).options().max_candidates; })
      .def_property_readonly("target_actions",
                             [](const VectorCore& v) { return v.env(0).options().target_actions; })
      .def_property_readonly("cpp_time_s", &VectorCore::cppSeconds);
}

}  // namespace scout::python
