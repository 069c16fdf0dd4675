#pragma once
/// Moving AI scenario files (.scen): "version 1" then one problem per line, nine
/// tab-separated fields: bucket, map, width, height, start x, start y, goal x,
/// goal y, optimal length.

#include <filesystem>
#include <string>
#include <vector>

#include "scout/grid/cell.hpp"

namespace scout::search {

struct Scenario {
  int bucket = 0;
  std::string map;
  int width = 0;
  int height = 0;
  Cell start;
  Cell goal;
  double optimal_length = 0.0;
  std::size_t line = 0;  ///< 1-based line in the file
};

/// Reads a scenario file; throws ParseError naming the file and line.
std::vector<Scenario> readScenarios(const std::filesystem::path& path);

}  // namespace scout::search
