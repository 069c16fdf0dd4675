// The scout command-line tool: one binary, one subcommand per job.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "commands.hpp"
#include "scout/core/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"scout: frontier-based exploration and coverage of 2-D grid worlds"};
  app.require_subcommand(1);
  int exit_code = 0;
  scout::cli::addMapCommand(app, exit_code);
  scout::cli::addPathCommand(app, exit_code);
  scout::cli::addRunCommand(app, exit_code);
  scout::cli::addExperimentCommand(app, exit_code);
  scout::cli::addReproduceCommand(app, exit_code);
  scout::cli::addDatasetCommand(app, exit_code);
  scout::cli::addTrainCommand(app, exit_code);
  scout::cli::addOptimumCommand(app, exit_code);
  scout::cli::addViewCommand(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const scout::Error& e) {
    std::cerr << "scout: error: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "scout: error: " << e.what() << '\n';
    return 2;
  }
  return exit_code;
}
