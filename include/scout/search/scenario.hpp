#pragma once
/// Moving AI scenario files (.scen): "version 1" then one problem per line, nine
/// tab-separated fields: bucket, map, width, height, start x, start y, goal x,
/// goal y, optimal length.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "scout/grid/cell.hpp"

namespace scout::search {

/// One benchmark problem.
struct Scenario {
  int bucket = 0;             ///< difficulty group (about optimal length / 4), >= 0
  std::string map;            ///< map file named by the problem (may include a folder)
  int width = 0;              ///< width of that map [cells], > 0
  int height = 0;             ///< height of that map [cells], > 0
  Cell start;                 ///< inside width x height
  Cell goal;                  ///< inside width x height
  double optimal_length = 0;  ///< 8-connected octile length [cells], printed to ~6 digits
  std::size_t line = 0;       ///< 1-based line in the file
};

/// Reads a scenario file. The header may be "version 1" or "version 1.0"; CRLF
/// line ends and blank lines at the end are accepted. Throws ParseError naming
/// the file and line for a missing or bad header, a wrong field count, a
/// non-numeric field, a negative or out-of-range coordinate or size, a negative
/// length, or a blank line followed by more problems; and naming the file when it
/// cannot be opened.
std::vector<Scenario> readScenarios(const std::filesystem::path& path);

}  // namespace scout::search
