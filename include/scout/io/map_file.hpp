#pragma once
/// Reading and writing maps in the formats users have: ROS map_server (YAML plus
/// PGM/PNG image), Moving AI `.map`, and plain PNG/PGM images (dark = occupied).
/// Every reader throws scout::ParseError naming the file, the line or byte offset
/// and what was expected; no reader trusts a size field before checking it
/// against the bytes present.

#include <array>
#include <filesystem>
#include <optional>
#include <string>

#include "scout/grid/grid.hpp"

namespace scout::io {

/// How a ROS image maps grey levels to cell states (map_server's `mode`).
enum class RosMode { Trinary, Scale, Raw };

/// The ROS map_server metadata of a map (defaults for maps from other formats).
struct RosMetadata {
  std::string image;                 ///< image file, relative to the YAML
  double resolution = 0.05;          ///< [m / cell]
  std::array<double, 3> origin{};    ///< x [m], y [m], yaw [rad] of the lower-left pixel
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
  RosMode mode = RosMode::Trinary;
};

/// A map as read from a file. `cells` may contain Unknown (ROS maps only).
struct MapFile {
  Grid<CellState> cells;
  RosMetadata ros;
};

/// Truth map from a map file: Unknown reads as Occupied (a truth map has only
/// Free and Occupied).
OccupancyGrid toTruth(const Grid<CellState>& cells);

/// Reads any supported map, choosing the format from the extension:
/// .map (Moving AI), .yaml/.yml (ROS), .pgm, .png (plain image).
MapFile readMap(const std::filesystem::path& path);
/// Convenience: readMap then toTruth.
OccupancyGrid readTruthMap(const std::filesystem::path& path);

/// Writes a map, choosing the format from the extension (.map, .yaml with a PGM
/// image beside it named after the YAML, .pgm, .png). Output is byte-identical for
/// the same grid. Writes to a temporary file and renames, so a failed write never
/// leaves a partial file in place.
void writeMap(const std::filesystem::path& path, const Grid<CellState>& cells,
              const RosMetadata& ros = {});

// Individual formats.
Grid<CellState> readMovingAiMap(const std::filesystem::path& path);
void writeMovingAiMap(const std::filesystem::path& path, const Grid<CellState>& cells);
MapFile readRosMap(const std::filesystem::path& yaml_path);
void writeRosMap(const std::filesystem::path& yaml_path, const Grid<CellState>& cells,
                 const RosMetadata& ros = {});
/// Grey-level image (8-bit); PGM (P2 or P5, maxval 1..65535) or PNG (any colour
/// type, reduced to 8-bit grey; colour channels averaged, alpha ignored).
Grid<std::uint8_t> readGreyImage(const std::filesystem::path& path);
void writeGreyImage(const std::filesystem::path& path, const Grid<std::uint8_t>& pixels);
/// Plain image map: grey < 128 occupied, else free.
Grid<CellState> readImageMap(const std::filesystem::path& path);

}  // namespace scout::io
