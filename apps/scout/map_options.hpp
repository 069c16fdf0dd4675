#pragma once
/// Command-line options that describe a generated map, shared by the commands
/// that generate one (`scout map generate`, `scout run`).

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>

#include "scout/io/map_file.hpp"
#include "scout/run/map_request.hpp"

namespace scout::cli {

/// The generated-map options (the library's MapRequest, shared with Python).
using MapOptions = run::MapRequest;

/// Registers --generator, --size, --width, --height and each generator's flags.
void addMapOptions(CLI::App& cmd, MapOptions& options);
using run::toGeneratorParams;
/// Registers --resolution: the cell size at which HouseExpo plans (.json) are read.
void addReadOptions(CLI::App& cmd, io::MapReadOptions& options);

/// Parses "X,Y"; std::nullopt for an empty string; ParameterError naming
/// `option` otherwise.
std::optional<Cell> parseCellOption(const std::string& option, const std::string& text);

}  // namespace scout::cli
