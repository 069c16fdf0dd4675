#pragma once
#include <string>
#include <utility>
/// Each subcommand of the scout tool registers itself on the CLI11 app. A
/// command's callback returns the process exit code through `exit_code`.

#include <CLI/CLI.hpp>

namespace scout::cli {

void addMapCommand(CLI::App& app, int& exit_code);
void addPathCommand(CLI::App& app, int& exit_code);
void addRunCommand(CLI::App& app, int& exit_code);
void addExperimentCommand(CLI::App& app, int& exit_code);
void addReproduceCommand(CLI::App& app, int& exit_code);
/// `scout reproduce h4`, registered by addReproduceCommand on its subcommand.
void addReproduceH4Command(CLI::App& reproduce, int& exit_code);
void addDatasetCommand(CLI::App& app, int& exit_code);
void addTrainCommand(CLI::App& app, int& exit_code);

/// Parses a shard option "I/K" (1 <= I <= K); throws ParameterError naming --shard.
std::pair<int, int> parseShard(const std::string& text);

}  // namespace scout::cli
