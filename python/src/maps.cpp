// Maps as numpy arrays: generators, readers and writers.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cstring>
#include <sstream>

#include "common.hpp"
#include "scout/core/error.hpp"
#include "scout/grid/map_generator.hpp"
#include "scout/io/map_file.hpp"
#include "scout/planner/planner_registry.hpp"
#include "scout/run/map_request.hpp"

namespace scout::python {

namespace {

std::string describe(const py::array& a) {
  std::ostringstream out;
  out << "dtype " << py::str(a.dtype()).cast<std::string>() << ", shape (";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) out << (i ? ", " : "") << a.shape(i);
  out << (a.ndim() == 1 ? ",)" : ")");
  return out.str();
}

}  // namespace

Grid<CellState> gridFromArray(const py::handle& object, const char* what, bool allow_unknown) {
  const std::string expected = std::string("a numpy.uint8 array of shape (height, width) with ") +
                               (allow_unknown ? "values 0 (unknown), 1 (free), 2 (occupied)"
                                              : "values 1 (free) and 2 (occupied)");
  if (!py::isinstance<py::array>(object)) {
    throw py::value_error(std::string(what) + ": expected " + expected + ", got " +
                          py::str(py::type::of(object)).cast<std::string>());
  }
  const auto array = py::reinterpret_borrow<py::array>(object);
  if (!(array.dtype().kind() == 'u' && array.dtype().itemsize() == 1) || array.ndim() != 2 ||
      array.shape(0) < 1 || array.shape(1) < 1) {
    throw py::value_error(std::string(what) + ": expected " + expected + ", got " +
                          describe(array));
  }
  if (array.shape(0) > (1 << 14) || array.shape(1) > (1 << 14)) {
    throw py::value_error(std::string(what) + ": expected at most 16384 x 16384 cells, got " +
                          describe(array));
  }
  const auto c = CellArray::ensure(array);
  const int height = static_cast<int>(c.shape(0));
  const int width = static_cast<int>(c.shape(1));
  Grid<CellState> grid(width, height);
  const std::uint8_t* data = c.data();
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const std::uint8_t v = data[i];
    if (v > 2 || (v == 0 && !allow_unknown)) {
      const Cell cell = grid.cell(i);
      throw py::value_error(std::string(what) + ": expected " + expected + ", got " +
                            std::to_string(v) + " at row " + std::to_string(cell.y) + ", column " +
                            std::to_string(cell.x));
    }
    grid[i] = static_cast<CellState>(v);
  }
  return grid;
}

CellArray arrayFromGrid(const Grid<CellState>& grid) {
  CellArray out({grid.height(), grid.width()});
  static_assert(sizeof(CellState) == 1);
  std::memcpy(out.mutable_data(), grid.data(), grid.size());
  return out;
}

CellArray arrayFromMask(const Mask& mask) {
  CellArray out({mask.height(), mask.width()});
  std::memcpy(out.mutable_data(), mask.data(), mask.size());
  return out;
}

py::array_t<std::int32_t> cellsArray(const std::vector<Cell>& cells) {
  py::array_t<std::int32_t> out({static_cast<py::ssize_t>(cells.size()), py::ssize_t{2}});
  auto v = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < cells.size(); ++i) {
    v(static_cast<py::ssize_t>(i), 0) = cells[i].x;
    v(static_cast<py::ssize_t>(i), 1) = cells[i].y;
  }
  return out;
}

Cell cellFromObject(const py::handle& object, const char* what) {
  try {
    const auto pair = object.cast<std::vector<long long>>();
    if (pair.size() == 2 && pair[0] >= -(1LL << 30) && pair[0] <= (1LL << 30) &&
        pair[1] >= -(1LL << 30) && pair[1] <= (1LL << 30)) {
      return Cell{static_cast<int>(pair[0]), static_cast<int>(pair[1])};
    }
  } catch (const py::cast_error&) {
  }
  throw py::value_error(std::string(what) + ": expected a cell (x, y) of two integers, got " +
                        py::repr(object).cast<std::string>());
}

namespace {

// read_map and marked_start: the file read with the options they share, the
// GIL released while it is read.
io::MapFile readMapFile(const std::filesystem::path& path, const std::string& image_rule,
                        int downsample) {
  io::MapReadOptions options;
  options.image_rule = io::parseImageRule(image_rule);
  options.downsample = downsample;
  py::gil_scoped_release release;
  return io::readMap(path, options);
}

}  // namespace

void initMaps(py::module_& m) {
  m.attr("UNKNOWN") = static_cast<int>(CellState::Unknown);
  m.attr("FREE") = static_cast<int>(CellState::Free);
  m.attr("OCCUPIED") = static_cast<int>(CellState::Occupied);

  m.def("generator_names", &mapGeneratorNames, "Map generator names.");
  m.def("planner_names", &plannerNames, "Planner names.");

  m.def(
      "generate",
      [](const std::string& generator, int size, std::uint64_t seed, int width, int height,
         double density, double density_min, double density_max, int max_obstacle, int min_room,
         int max_room, int door, int corridor, int wall, double loops, int fp_corridor,
         int fp_min_room, int fp_max_room, int fp_door, int fp_notches, double fp_notch_size,
         double furniture) {
        run::MapRequest r;
        r.generator = generator;
        r.size = size;
        r.width = width;
        r.height = height;
        r.density = density;
        r.density_min = density_min;
        r.density_max = density_max;
        r.max_obstacle_size = max_obstacle;
        r.rooms.min_room_size = min_room;
        r.rooms.max_room_size = max_room;
        r.rooms.door_width = door;
        r.maze.corridor_width = corridor;
        r.maze.wall_thickness = wall;
        r.maze.loop_fraction = loops;
        r.floorplan.corridor_width = fp_corridor;
        r.floorplan.min_room_size = fp_min_room;
        r.floorplan.max_room_size = fp_max_room;
        r.floorplan.door_width = fp_door;
        r.floorplan.notches = fp_notches;
        r.floorplan.notch_size = fp_notch_size;
        r.floorplan.furniture = furniture;
        OccupancyGrid grid;
        {
          py::gil_scoped_release release;
          grid = generateMap(run::toGeneratorParams(r), seed);
        }
        return arrayFromGrid(grid);
      },
      py::arg("generator") = "rectangles", py::kw_only(), py::arg("size") = 50, py::arg("seed") = 1,
      py::arg("width") = 0, py::arg("height") = 0, py::arg("density") = -1.0,
      py::arg("density_min") = -1.0, py::arg("density_max") = -1.0,
      py::arg("max_obstacle") = RandomRectanglesParams{}.max_obstacle_size,
      py::arg("min_room") = RoomsParams{}.min_room_size,
      py::arg("max_room") = RoomsParams{}.max_room_size, py::arg("door") = RoomsParams{}.door_width,
      py::arg("corridor") = MazeParams{}.corridor_width,
      py::arg("wall") = MazeParams{}.wall_thickness, py::arg("loops") = MazeParams{}.loop_fraction,
      py::arg("fp_corridor") = FloorplanParams{}.corridor_width,
      py::arg("fp_min_room") = FloorplanParams{}.min_room_size,
      py::arg("fp_max_room") = FloorplanParams{}.max_room_size,
      py::arg("fp_door") = FloorplanParams{}.door_width,
      py::arg("fp_notches") = FloorplanParams{}.notches,
      py::arg("fp_notch_size") = FloorplanParams{}.notch_size,
      py::arg("furniture") = FloorplanParams{}.furniture,
      "Generates a map, exactly as `scout map generate` / `scout run` do for the same\n"
      "generator, size and seed. Returns a (height, width) uint8 array: 1 free,\n"
      "2 occupied. size, width, height, max_obstacle, min_room, max_room, door,\n"
      "corridor, wall and the floorplan's fp_corridor, fp_min_room, fp_max_room,\n"
      "fp_door are in [cells]; density, density_min, density_max are occupied\n"
      "fractions (-1: the generator's default); loops, fp_notch_size (of the map\n"
      "side) and furniture (of each room's floor) are fractions; fp_notches is a\n"
      "count. Raises ValueError for a bad parameter.");

  m.def(
      "read_map",
      [](const std::filesystem::path& path, const std::string& image_rule, int downsample) {
        const io::MapFile file = readMapFile(path, image_rule, downsample);
        return arrayFromGrid(file.cells);
      },
      py::arg("path"), py::kw_only(), py::arg("image_rule") = "auto", py::arg("downsample") = 1,
      "Reads a map file (.map Moving AI, .yaml ROS map_server, .png/.pgm image, a\n"
      "DungeonMaps PNG) as a (height, width) uint8 array: 0 unknown (ROS maps only),\n"
      "1 free, 2 occupied. image_rule: 'auto' (DungeonMaps' rule when the start marker\n"
      "is there), 'plain' or 'dungeon'; downsample: coarsen by this factor (1 .. 64; a\n"
      "cell is occupied when any cell under it is). Raises scout.ParseError (a\n"
      "ValueError) naming the file and line for a bad file, ValueError for a bad option.");

  m.def(
      "marked_start",
      [](const std::filesystem::path& path, const std::string& image_rule,
         int downsample) -> py::object {
        const io::MapFile file = readMapFile(path, image_rule, downsample);
        if (!file.start) return py::none();
        return py::make_tuple(file.start->x, file.start->y);
      },
      py::arg("path"), py::kw_only(), py::arg("image_rule") = "auto", py::arg("downsample") = 1,
      "The start (x, y) a map file marks (DungeonMaps' robot marker: the 128th of its\n"
      "pixels), on the map as read_map returns it with the same options; None when\n"
      "it marks none.");

  m.def(
      "write_map",
      [](const std::filesystem::path& path, const py::handle& grid) {
        const Grid<CellState> cells = gridFromArray(grid, "grid", true);
        py::gil_scoped_release release;
        io::writeMap(path, cells);
      },
      py::arg("path"), py::arg("grid"),
      "Writes a (height, width) uint8 array (0 unknown, 1 free, 2 occupied) as a map\n"
      "file; the format comes from the extension (.map, .yaml + .pgm, .pgm, .png).\n"
      "Only .yaml keeps unknown cells (see read_map).");
}

}  // namespace scout::python
