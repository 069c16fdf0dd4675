// `scout map generate` and `scout map info`.
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "commands.hpp"
#include "scout/core/error.hpp"
#include "scout/grid/components.hpp"
#include "scout/grid/map_generator.hpp"
#include "scout/grid/start_cell.hpp"
#include "scout/io/map_file.hpp"
#include "scout/world/coverage.hpp"

namespace scout::cli {
namespace {

struct GenerateOptions {
  std::string generator = "rectangles";
  int size = 50;
  int width = 0;
  int height = 0;
  std::uint64_t seed = 1;
  std::string out;
  // rectangles
  double density = -1;
  double density_min = -1;
  double density_max = -1;
  int max_obstacle_size = RandomRectanglesParams{}.max_obstacle_size;
  // rooms
  RoomsParams rooms;
  // maze
  MazeParams maze;
};

MapGeneratorParams toParams(const GenerateOptions& o) {
  const int width = o.width > 0 ? o.width : o.size;
  const int height = o.height > 0 ? o.height : o.size;
  MapGeneratorParams params = defaultMapGeneratorParams(o.generator);
  if (auto* p = std::get_if<RandomRectanglesParams>(&params)) {
    p->width = width;
    p->height = height;
    p->max_obstacle_size = o.max_obstacle_size;
    if (o.density >= 0) p->density_min = p->density_max = o.density;
    if (o.density_min >= 0) p->density_min = o.density_min;
    if (o.density_max >= 0) p->density_max = o.density_max;
  } else if (auto* r = std::get_if<RoomsParams>(&params)) {
    *r = o.rooms;
    r->width = width;
    r->height = height;
  } else if (auto* m = std::get_if<MazeParams>(&params)) {
    *m = o.maze;
    m->width = width;
    m->height = height;
  }
  return params;
}

std::optional<Cell> parseCell(const std::string& text) {
  if (text.empty()) return std::nullopt;
  std::istringstream in(text);
  Cell c;
  char comma = 0;
  if (!(in >> c.x >> comma >> c.y) || comma != ',' || !in.eof()) {
    throw ParameterError("--start", text, "two integers X,Y");
  }
  return c;
}

void addGenerate(CLI::App& map, int& exit_code) {
  auto options = std::make_shared<GenerateOptions>();
  CLI::App* cmd = map.add_subcommand("generate", "Generate a map and write it to a file");
  cmd->add_option("--generator", options->generator, "rectangles (the paper's), rooms or maze")
      ->capture_default_str();
  cmd->add_option("--size", options->size, "Side L of an L x L map [cells]")->capture_default_str();
  cmd->add_option("--width", options->width, "Width [cells] (overrides --size)");
  cmd->add_option("--height", options->height, "Height [cells] (overrides --size)");
  cmd->add_option("--seed", options->seed, "Random seed")->capture_default_str();
  cmd->add_option("--out", options->out, "Output file: .png, .pgm, .map or .yaml")->required();
  cmd->add_option("--density", options->density, "rectangles: fixed occupied fraction rho");
  cmd->add_option("--density-min", options->density_min, "rectangles: lowest density");
  cmd->add_option("--density-max", options->density_max, "rectangles: highest density");
  cmd->add_option("--max-obstacle", options->max_obstacle_size,
                  "rectangles: largest obstacle side s_max [cells]")
      ->capture_default_str();
  cmd->add_option("--min-room", options->rooms.min_room_size, "rooms: smallest room side")
      ->capture_default_str();
  cmd->add_option("--max-room", options->rooms.max_room_size, "rooms: largest room side")
      ->capture_default_str();
  cmd->add_option("--door", options->rooms.door_width, "rooms: door width")->capture_default_str();
  cmd->add_option("--corridor", options->maze.corridor_width, "maze: corridor width")
      ->capture_default_str();
  cmd->add_option("--wall", options->maze.wall_thickness, "maze: wall thickness")
      ->capture_default_str();
  cmd->add_option("--loops", options->maze.loop_fraction, "maze: fraction of walls opened")
      ->capture_default_str();
  cmd->callback([options, &exit_code] {
    const OccupancyGrid grid = generateMap(toParams(*options), options->seed);
    io::writeMap(options->out, grid);
    std::cout << "wrote " << options->out << " (" << options->generator << ", " << grid.width()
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
  };
  auto options = std::make_shared<InfoOptions>();
  CLI::App* cmd = map.add_subcommand("info", "Print a map's size, counts, components, R and C");
  cmd->add_option("file", options->file, "Map file (.png, .pgm, .map, .yaml)")->required();
  cmd->add_option("--start", options->start,
                  "Start cell X,Y (default: the start-cell rule drawn from --seed)");
  cmd->add_option("--seed", options->seed, "Seed of the default start cell")->capture_default_str();
  cmd->add_option("--connectivity", options->connectivity, "Motion model: 4 or 8")
      ->check(CLI::IsMember({4, 8}))
      ->capture_default_str();
  cmd->callback([options, &exit_code] {
    const io::MapFile file = io::readMap(options->file);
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
              << "components: " << components.count() << " ("
              << options->connectivity << "-connected)\n";
    if (components.count() > 0) {
      std::cout << "largest component: "
                << components.sizes[static_cast<std::size_t>(components.largest())] << '\n';
    }
    std::optional<Cell> start = parseCell(options->start);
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
    std::cout << "start: " << start->x << ',' << start->y << '\n'
              << "R (reachable): " << target.reachable_count << '\n'
              << "C (coverable): " << target.coverable_count << '\n';
    exit_code = 0;
  });
}

}  // namespace

void addMapCommand(CLI::App& app, int& exit_code) {
  CLI::App* map = app.add_subcommand("map", "Generate maps and inspect map files");
  map->require_subcommand(1);
  addGenerate(*map, exit_code);
  addInfo(*map, exit_code);
}

}  // namespace scout::cli
