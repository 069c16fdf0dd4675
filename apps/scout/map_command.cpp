// `scout map generate`, `scout map info` and `scout map convert`.
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "commands.hpp"
#include "map_options.hpp"
#include "scout/core/error.hpp"
#include "scout/grid/components.hpp"
#include "scout/grid/map_generator.hpp"
#include "scout/grid/start_cell.hpp"
#include "scout/io/map_convert.hpp"
#include "scout/io/map_file.hpp"
#include "scout/world/coverage.hpp"

namespace scout::cli {
namespace {

void addGenerate(CLI::App& map, int& exit_code) {
  struct GenerateOptions {
    MapOptions map;
    std::uint64_t seed = 1;
    std::string out;
  };
  auto options = std::make_shared<GenerateOptions>();
  CLI::App* cmd = map.add_subcommand("generate", "Generate a map and write it to a file");
  addMapOptions(*cmd, options->map);
  cmd->add_option("--seed", options->seed, "Random seed")->capture_default_str();
  cmd->add_option("--out", options->out, "Output file: .png, .pgm, .map or .yaml")->required();
  cmd->callback([options, &exit_code] {
    const OccupancyGrid grid = generateMap(toGeneratorParams(options->map), options->seed);
    io::writeMap(options->out, grid);
    std::cout << "wrote " << options->out << " (" << options->map.generator << ", " << grid.width()
              << " x " << grid.height() << ", seed " << options->seed << ")\n";
    exit_code = 0;
  });
}

void addInfo(CLI::App& map, int& exit_code) {
  struct InfoOptions {
    std::string file;
    std::string start;
    std::uint64_t seed = 1;
    int connectivity = 4;
    io::MapReadOptions read;
  };
  auto options = std::make_shared<InfoOptions>();
  CLI::App* cmd = map.add_subcommand("info", "Print a map's size, counts, components, R and C");
  cmd->add_option("file", options->file, "Map file (.png, .pgm, .map, .yaml, .json)")->required();
  addReadOptions(*cmd, options->read);
  cmd->add_option("--start", options->start,
                  "Start cell X,Y (default: the file's start marker, else the start-cell rule "
                  "drawn from --seed)");
  cmd->add_option("--seed", options->seed, "Seed of the default start cell")->capture_default_str();
  cmd->add_option("--connectivity", options->connectivity, "Motion model: 4 or 8")
      ->check(CLI::IsMember({4, 8}))
      ->capture_default_str();
  cmd->callback([options, &exit_code] {
    const io::MapFile file = io::readMap(options->file, options->read);
    const Connectivity connectivity =
        options->connectivity == 8 ? Connectivity::Eight : Connectivity::Four;
    std::size_t counts[3] = {0, 0, 0};
    for (CellState s : file.cells) ++counts[static_cast<int>(s)];
    const OccupancyGrid truth = io::toTruth(file.cells);
    const Components components = freeComponents(truth, connectivity);
    std::cout << "file: " << options->file << '\n'
              << "size: " << truth.width() << " x " << truth.height() << '\n'
              << "free: " << counts[1] << '\n'
              << "occupied: " << counts[2] << '\n'
              << "unknown: " << counts[0] << " (read as occupied)\n"
              << "components: " << components.count() << " (" << options->connectivity
              << "-connected)\n";
    if (components.count() > 0) {
      std::cout << "largest component: "
                << components.sizes[static_cast<std::size_t>(components.largest())] << '\n';
    }
    std::optional<Cell> start = parseCellOption("--start", options->start);
    const bool marked = !start && file.start;
    if (marked) start = file.start;
    if (!start) start = drawStartCell(truth, options->seed);
    if (!start) {
      std::cout << "start: none (no free cell)\n";
      exit_code = 0;
      return;
    }
    if (!truth.contains(*start) || truth(*start) != CellState::Free) {
      std::ostringstream cell;
      cell << *start;
      throw ParameterError("--start", cell.str(), "a free cell inside the map");
    }
    const CoverageTarget target = coverageTarget(truth, *start, connectivity);
    std::cout << "start: " << start->x << ',' << start->y << (marked ? " (marked in the file)" : "")
              << '\n'
              << "R (reachable): " << target.reachable_count << '\n'
              << "C (coverable): " << target.coverable_count << '\n';
    exit_code = 0;
  });
}

void addConvert(CLI::App& map, int& exit_code) {
  struct ConvertOptions {
    std::string in;
    std::string out;
    io::MapConvertParams params;
  };
  auto options = std::make_shared<ConvertOptions>();
  CLI::App* cmd = map.add_subcommand(
      "convert", "Resample a map to coarser cells (a coarse cell is occupied if any fine one is)");
  cmd->add_option("in", options->in, "Input map (.png, .pgm, .map, .yaml, .json)")->required();
  cmd->add_option("out", options->out, "Output map (.png, .pgm, .map, .yaml)")->required();
  cmd->add_option("--resolution", options->params.resolution,
                  "Output cell size [m / cell; cell units of the input for .map and images]")
      ->required();
  cmd->add_option("--source-resolution", options->params.source_resolution,
                  "Input cell size (default: the YAML's, the HouseExpo read resolution, 1 for "
                  ".map and images)");
  cmd->add_option("--read-resolution", options->params.read.resolution,
                  "HouseExpo input: rasterise at this cell size first [m / cell]")
      ->capture_default_str();
  cmd->callback([options, &exit_code] {
    const io::MapConvertResult r = io::convertMap(options->in, options->out, options->params);
    std::cout << "wrote " << options->out << " (" << r.cells.width() << " x " << r.cells.height()
              << " cells of " << formatNumber(options->params.resolution) << ", from " << r.width
              << " x " << r.height << " cells of " << formatNumber(r.source_resolution) << ")\n";
    exit_code = 0;
  });
}

}  // namespace

void addMapCommand(CLI::App& app, int& exit_code) {
  CLI::App* map = app.add_subcommand("map", "Generate maps and inspect map files");
  map->require_subcommand(1);
  addGenerate(*map, exit_code);
  addInfo(*map, exit_code);
  addConvert(*map, exit_code);
}

}  // namespace scout::cli
