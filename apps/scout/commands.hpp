#pragma once
#include <cstdlib>
#include <string>
#include <utility>
/// Each subcommand of the scout tool registers itself on the CLI11 app. A
/// command's callback returns the process exit code through `exit_code`.

#include <CLI/CLI.hpp>

#include "scout/core/data_dir.hpp"

namespace scout::cli {

void addMapCommand(CLI::App& app, int& exit_code);
void addPathCommand(CLI::App& app, int& exit_code);
void addRunCommand(CLI::App& app, int& exit_code);
void addExperimentCommand(CLI::App& app, int& exit_code);
/// `scout experiment slurm`, registered by addExperimentCommand on its subcommand.
void addExperimentSlurmCommand(CLI::App& experiment, int& exit_code);
/// `scout experiment replay`, registered by addExperimentCommand on its subcommand.
void addExperimentReplayCommand(CLI::App& experiment, int& exit_code);
void addReproduceCommand(CLI::App& app, int& exit_code);
/// `scout reproduce h4`, registered by addReproduceCommand on its subcommand.
void addReproduceH4Command(CLI::App& reproduce, int& exit_code);
void addDatasetCommand(CLI::App& app, int& exit_code);
void addTrainCommand(CLI::App& app, int& exit_code);
/// `scout optimum`: the bracket LB <= OPT <= UB of the offline coverage walk.
void addOptimumCommand(CLI::App& app, int& exit_code);
/// `scout view`: serves a replay.html on localhost.
void addViewCommand(CLI::App& app, int& exit_code);

/// The shipped H3 model (core/data_dir.hpp), or its name relative to the
/// current folder when no shipped files are found.
inline std::string defaultH3Model() {
  return shippedFile("models/h3_d40_T1.pt").value_or("models/h3_d40_T1.pt").string();
}

/// The default cache folder of `scout reproduce`: $SCOUT_REPRODUCE_CACHE when
/// set, else build/reproduce-cache in the current folder.
inline std::string defaultReproduceCache() {
  const char* env = std::getenv("SCOUT_REPRODUCE_CACHE");
  return env != nullptr && *env != '\0' ? env : "build/reproduce-cache";
}

/// Parses a shard option "I/K" (1 <= I <= K); throws ParameterError naming --shard.
std::pair<int, int> parseShard(const std::string& text);

}  // namespace scout::cli
