#pragma once
// The keyword parameters of scout.run_episode and the environments, parsed
// into the library's run::RunParams and validated by the same code as
// `scout run` (so a bad value raises ValueError with the CLI's message).

#include <memory>
#include <string>

#include "common.hpp"
#include "python_h3.hpp"
#include "scout/run/run_params.hpp"

namespace scout::python {

/// A planner ready to build, with its H3 model (a file or a Python callable).
struct PlannerSetup {
  run::RunParams params;
  EpisodeParams episode;
  PlannerConfig config;
  run::RunModel file_model;  ///< a model file (H3, or "learned"'s cost-to-go)
  std::unique_ptr<PythonFutureReturn> python_model;

  [[nodiscard]] FutureReturnModel* h3() const {
    return file_model.model ? file_model.model.get() : python_model.get();
  }
  [[nodiscard]] std::string modelPath() const;
  [[nodiscard]] int modelD() const;
  /// Any registered planner; `truth` (which "bound" looks at) must outlive it.
  [[nodiscard]] std::unique_ptr<Planner> makePlanner(const OccupancyGrid& truth) const;
};

/// Takes the run parameters out of `kwargs` (what is left is the caller's):
/// episode_seed, alpha, beta, gamma, delta, N, k, filter_mask, reference,
/// radius, sensor, occlusion, connectivity, replan, max_steps, model,
/// no_model, state_size, and for "bound" / "rollout" base, horizon,
/// rollout_seeds, samples, prior, budget_ms, rollout_threads. A wrongly typed
/// value raises TypeError.
std::shared_ptr<PlannerSetup> takePlannerSetup(const std::string& planner, std::uint64_t seed,
                                               py::dict& kwargs);

/// TypeError naming the first key left in `kwargs` (and the accepted ones).
void refuseUnknown(const py::dict& kwargs, const char* function, const char* accepted);

}  // namespace scout::python
