#pragma once
/// The sensor, motion and end-rule options of `scout run`, shared with
/// `scout dataset` so that a dataset is labelled in the world a run explores.

#include <CLI/CLI.hpp>

#include "scout/run/run_params.hpp"

namespace scout::cli {

/// Registers -r/--radius, --sensor, --occlusion, the laser's --range, --fov,
/// --beams, --range-noise and --noise-seed, --connectivity and
/// --done-unexplored into `params`; run::episodeParams validates them (its
/// errors name these options).
void addWorldOptions(CLI::App& cmd, run::RunParams& params);

}  // namespace scout::cli
