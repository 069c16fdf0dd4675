#pragma once
/// Reading and writing maps in the formats users have: ROS map_server (YAML plus
/// PGM/PNG image), Moving AI `.map`, plain PNG/PGM images (dark = occupied) and,
/// read only, HouseExpo floor plans (`.json`, scout/io/houseexpo_map.hpp).
/// Every reader throws scout::ParseError naming the file, the line or byte offset
/// and what was expected; no reader trusts a size field before checking it
/// against the bytes present.

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "scout/core/data_split.hpp"
#include "scout/grid/grid.hpp"

namespace scout::io {

/// How a ROS image maps grey levels to cell states (map_server's `mode`).
enum class RosMode { Trinary, Scale, Raw };

/// The ROS map_server metadata of a map (defaults for maps from other formats).
struct RosMetadata {
  std::string image;               ///< image file, relative to the YAML
  double resolution = 0.05;        ///< [m / cell]
  std::array<double, 3> origin{};  ///< x [m], y [m], yaw [rad] of the lower-left pixel
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
  RosMode mode = RosMode::Trinary;
};

/// A map as read from a file. `cells` may contain Unknown (ROS maps only).
struct MapFile {
  Grid<CellState> cells;
  RosMetadata ros;
  /// The start the file marks (DungeonMaps' robot marker,
  /// scout/io/dungeon_map.hpp); nullopt when it marks none.
  std::optional<Cell> start;
};

/// Grey levels of written images (map_saver's): they read back as the same
/// states through readRosMap with the default thresholds.
inline constexpr std::uint8_t kOccupiedGrey = 0;
inline constexpr std::uint8_t kUnknownGrey = 205;
inline constexpr std::uint8_t kFreeGrey = 254;

/// Image of a map in the grey levels above (Occupied 0, Unknown 205, Free 254).
Grid<std::uint8_t> toGreyLevels(const Grid<CellState>& cells);

/// Truth map from a map file: Unknown reads as Occupied (a truth map has only
/// Free and Occupied).
OccupancyGrid toTruth(const Grid<CellState>& cells);

/// How a plain image (.png, .pgm) reads as cells.
enum class ImageRule : std::uint8_t {
  Automatic,  ///< DungeonMaps when the image holds the start marker (grey 208), else Plain
  Plain,      ///< grey < 128 occupied, else free (channels averaged)
  Dungeon,    ///< the DungeonMaps rule: luma grey > 150 free, the marker gives the start
};
/// "auto", "plain", "dungeon".
const char* toString(ImageRule rule) noexcept;
/// The inverse of toString; throws ParameterError naming `parameter` otherwise.
ImageRule parseImageRule(const std::string& text, const std::string& parameter = "image_rule");

/// How to read maps: the resolution at which vector floor plans (HouseExpo
/// .json) are rasterised, the rule for plain images, and a factor to coarsen
/// any map by after reading.
struct MapReadOptions {
  double resolution = 0.1;  ///< [m / cell], HouseExpo plans only; 0.005 .. 10
  ImageRule image_rule = ImageRule::Automatic;
  /// Cells per output cell along each side, 1 .. 64 (1 = as read). A coarse
  /// cell is Occupied when any cell under it is (scout::coarsen, which never
  /// opens a wall); a marked start moves to the coarse cell holding it, or to
  /// the nearest free coarse cell when that one is not free. The ROS
  /// resolution is multiplied by the factor.
  int downsample = 1;
  void validate() const;
  friend bool operator==(const MapReadOptions&, const MapReadOptions&) = default;
};

/// Reads any supported map, choosing the format from the extension (any case):
/// .map (Moving AI), .yaml/.yml (ROS), .pgm, .png (plain image), .json (HouseExpo,
/// rasterised at options.resolution; its `ros` gets that resolution and the
/// plan's origin). Other maps that are not ROS maps get the default `ros`
/// metadata. Throws ParseError for an unknown extension, a missing file and any
/// malformed content, ParameterError for bad options.
MapFile readMap(const std::filesystem::path& path, const MapReadOptions& options = {});
/// Convenience: readMap then toTruth.
OccupancyGrid readTruthMap(const std::filesystem::path& path, const MapReadOptions& options = {});
/// Whether readMap reads files with this path's extension.
bool isReadableMapFile(const std::filesystem::path& path);
/// The extensions readMap reads, for messages: ".map, .yaml, .yml, .pgm, .png or .json".
const char* readableMapExtensions() noexcept;
/// The files directly in `dir` that readMap reads (isReadableMapFile) and
/// whose names are in `split` (core/data_split.hpp), sorted by path and
/// lexically normal; without the first `offset` of them, and only the next
/// `count` when count > 0. The list of a folder map set (experiment configs,
/// dataset designs) and of `scout dataset --map-folder`. Throws ParseError
/// when `dir` is not a folder.
std::vector<std::filesystem::path> listMapFiles(const std::filesystem::path& dir,
                                                FileSplit split = FileSplit::All, int count = 0,
                                                int offset = 0);

/// Writes a map, choosing the format from the extension (.map, .yaml/.yml with a
/// PGM image beside it named after the YAML, .pgm, .png). Output is byte-identical
/// for the same grid. Writes to a temporary file and renames, so a failed write
/// never leaves a partial file in place. Only .yaml keeps Unknown cells: .map
/// writes them blocked (`@`) and a plain image read back by readImageMap sees the
/// Unknown grey (205) as Free. Throws ParameterError for an unknown extension or
/// an empty grid, scout::Error when the file cannot be written.
void writeMap(const std::filesystem::path& path, const Grid<CellState>& cells,
              const RosMetadata& ros = {});

// Individual formats. Sizes are capped at 2^28 cells.

/// Moving AI `.map`: `type octile`, `height H`, `width W`, `map`, then H rows of
/// W characters (LF or CRLF). `.` `G` `S` read as Free, `@` `O` `T` `W` as
/// Occupied; anything else is a ParseError naming the line and column.
Grid<CellState> readMovingAiMap(const std::filesystem::path& path);
/// Writes `.` for Free and `@` for everything else.
void writeMovingAiMap(const std::filesystem::path& path, const Grid<CellState>& cells);
/// ROS map_server map: the YAML keys image, resolution, origin, negate,
/// occupied_thresh and free_thresh are required, mode is optional. Pixel p =
/// (255 - v) / 255 (v / 255 when negated): p > occupied_thresh Occupied,
/// p < free_thresh Free, else Unknown (map_server's strict comparisons). Mode
/// scale reads the same (its in-between costs have no CellState, so they read
/// Unknown); mode raw reads the value r (0..100, percent occupied) as p = r / 100,
/// and r > 100 as Unknown.
MapFile readRosMap(const std::filesystem::path& yaml_path);
/// Writes the YAML and, beside it, a P5 PGM named after the YAML stem. The YAML
/// gets `ros`'s resolution and origin; image, mode (trinary), negate (0) and the
/// thresholds (0.65, 0.196) are fixed so that the image reads back exactly.
void writeRosMap(const std::filesystem::path& yaml_path, const Grid<CellState>& cells,
                 const RosMetadata& ros = {});
/// Grey-level image (8-bit); PGM (P2 or P5, maxval 1..65535, scaled to 0..255) or
/// PNG (any colour type, reduced to 8-bit grey; colour channels averaged, alpha
/// ignored). The format comes from the extension (.pgm, .png), else from the
/// file's first bytes.
Grid<std::uint8_t> readGreyImage(const std::filesystem::path& path);
/// Writes a P5 PGM (maxval 255) for .pgm, an 8-bit grey PNG for .png.
void writeGreyImage(const std::filesystem::path& path, const Grid<std::uint8_t>& pixels);
/// Plain image map: grey < 128 occupied, else free.
Grid<CellState> readImageMap(const std::filesystem::path& path);
/// An image by `rule` (ImageRule); the DungeonMaps rule also gives the start.
MapFile readImageMap(const std::filesystem::path& path, ImageRule rule);

}  // namespace scout::io
