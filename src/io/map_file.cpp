#include "scout/io/map_file.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdint>
#include <fstream>
#include <optional>
#include <random>
#include <string>
#include <system_error>

#include "file_access.hpp"
#include "scout/core/error.hpp"
#include "scout/grid/resample.hpp"
#include "scout/io/houseexpo_map.hpp"

namespace scout::io {

namespace fs = std::filesystem;

namespace detail {

namespace {

// 1 GiB holds the largest map any reader accepts (2^28 cells, even as 16-bit
// PGM) with room to spare; anything bigger is refused before it is read.
constexpr std::uintmax_t kMaxFileBytes = std::uintmax_t{1} << 30;

// A name no other writer picks, so concurrent writes to one folder never share
// a temporary file.
fs::path temporaryPathFor(const fs::path& path) {
  static thread_local std::mt19937_64 engine{std::random_device{}()};
  return path.parent_path() / ("." + path.filename().string() + ".tmp-" + std::to_string(engine()));
}

[[noreturn]] void throwWriteError(const fs::path& path, const fs::path& temporary,
                                  const std::string& why) {
  std::error_code ignored;
  fs::remove(temporary, ignored);
  throw Error("cannot write " + path.string() + ": " + why);
}

}  // namespace

std::string readFileBytes(const fs::path& path) {
  const std::string file = path.string();
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (status.type() == fs::file_type::not_found) throw ParseError(file, "file not found");
  if (error) throw ParseError(file, "cannot access the file: " + error.message());
  if (!fs::is_regular_file(status)) throw ParseError(file, "not a regular file");
  const std::uintmax_t size = fs::file_size(path, error);
  if (error) throw ParseError(file, "cannot read the file size: " + error.message());
  if (size > kMaxFileBytes) {
    throw ParseError(file, "file of " + std::to_string(size) + " bytes is larger than the " +
                               std::to_string(kMaxFileBytes) + "-byte limit for map files");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(file, "cannot open the file for reading");
  // Read what is there rather than trusting the size: the file may change meanwhile.
  std::string bytes;
  std::array<char, 1 << 16> chunk{};
  while (in.read(chunk.data(), chunk.size()) || in.gcount() > 0) {
    bytes.append(chunk.data(), static_cast<std::size_t>(in.gcount()));
    if (bytes.size() > kMaxFileBytes) throw ParseError(file, "file grew past the size limit");
  }
  if (in.bad()) throw ParseError(file, "read error");
  return bytes;
}

std::string lowerExtension(const fs::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

}  // namespace detail

void writeFileAtomically(const fs::path& path, std::string_view bytes) {
  using detail::throwWriteError;
  const fs::path temporary = detail::temporaryPathFor(path);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throwWriteError(path, temporary, "cannot create " + temporary.string());
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) throwWriteError(path, temporary, "write to " + temporary.string() + " failed");
  }
  std::error_code error;
  fs::rename(temporary, path, error);
  if (error) throwWriteError(path, temporary, "rename failed: " + error.message());
}

namespace {

enum class Format { MovingAi, Ros, Image, HouseExpo };

constexpr const char* kKnownExtensions = ".map, .yaml, .yml, .pgm or .png";
constexpr const char* kReadableExtensions = ".map, .yaml, .yml, .pgm, .png or .json";

std::optional<Format> formatOf(const fs::path& path) {
  const std::string extension = detail::lowerExtension(path);
  if (extension == ".map") return Format::MovingAi;
  if (extension == ".yaml" || extension == ".yml") return Format::Ros;
  if (extension == ".pgm" || extension == ".png") return Format::Image;
  if (extension == ".json") return Format::HouseExpo;
  return std::nullopt;
}

Format readFormatOf(const fs::path& path) {
  if (const auto format = formatOf(path)) return *format;
  throw ParseError(path.string(), "unknown map file extension '" + path.extension().string() +
                                      "': expected " + kReadableExtensions);
}

Format writeFormatOf(const fs::path& path) {
  if (const auto format = formatOf(path); format && *format != Format::HouseExpo) return *format;
  throw ParameterError("extension of " + path.string(), "'" + path.extension().string() + "'",
                       kKnownExtensions);
}

}  // namespace

Grid<std::uint8_t> toGreyLevels(const Grid<CellState>& cells) {
  Grid<std::uint8_t> pixels(cells.width(), cells.height());
  std::transform(cells.begin(), cells.end(), pixels.begin(), [](CellState state) {
    switch (state) {
      case CellState::Free:
        return kFreeGrey;
      case CellState::Occupied:
        return kOccupiedGrey;
      case CellState::Unknown:
        break;
    }
    return kUnknownGrey;
  });
  return pixels;
}

OccupancyGrid toTruth(const Grid<CellState>& cells) {
  OccupancyGrid truth = cells;
  std::replace(truth.begin(), truth.end(), CellState::Unknown, CellState::Occupied);
  return truth;
}

const char* toString(ImageRule rule) noexcept {
  switch (rule) {
    case ImageRule::Plain:
      return "plain";
    case ImageRule::Dungeon:
      return "dungeon";
    case ImageRule::Automatic:
      break;
  }
  return "auto";
}

ImageRule parseImageRule(const std::string& text, const std::string& parameter) {
  for (const ImageRule rule : {ImageRule::Automatic, ImageRule::Plain, ImageRule::Dungeon}) {
    if (text == toString(rule)) return rule;
  }
  throw ParameterError(parameter, "'" + text + "'", "auto, plain or dungeon");
}

void MapReadOptions::validate() const {
  HouseExpoParams{resolution}.validate();
  if (downsample < 1 || downsample > 64) {
    throw ParameterError("downsample", std::to_string(downsample), "an integer in 1 .. 64");
  }
}

namespace {

// The free coarse cell nearest to `cell` (Euclidean, ties in row-major order);
// `cell` itself when free, nullopt when no cell is free.
std::optional<Cell> nearestFree(const Grid<CellState>& cells, Cell cell) {
  if (cells.contains(cell) && cells(cell) == CellState::Free) return cell;
  std::optional<Cell> best;
  long long best_d2 = 0;
  for (int y = 0; y < cells.height(); ++y) {
    for (int x = 0; x < cells.width(); ++x) {
      if (cells(Cell{x, y}) != CellState::Free) continue;
      const long long dx = x - cell.x;
      const long long dy = y - cell.y;
      const long long d2 = dx * dx + dy * dy;
      if (!best || d2 < best_d2) {
        best = Cell{x, y};
        best_d2 = d2;
      }
    }
  }
  return best;
}

MapFile downsampled(MapFile file, int factor) {
  if (factor == 1) return file;
  file.cells = coarsen(file.cells, 1, factor);
  file.ros.resolution *= factor;
  if (file.start)
    file.start = nearestFree(file.cells, {file.start->x / factor, file.start->y / factor});
  return file;
}

MapFile readAsStored(const fs::path& path, const MapReadOptions& options) {
  switch (readFormatOf(path)) {
    case Format::MovingAi:
      return MapFile{readMovingAiMap(path), {}, std::nullopt};
    case Format::Ros:
      return readRosMap(path);
    case Format::HouseExpo:
      return readHouseExpoMap(path, HouseExpoParams{options.resolution});
    case Format::Image:
      break;
  }
  return readImageMap(path, options.image_rule);
}

}  // namespace

bool isReadableMapFile(const fs::path& path) { return formatOf(path).has_value(); }

const char* readableMapExtensions() noexcept { return kReadableExtensions; }

std::vector<fs::path> listMapFiles(const fs::path& dir, FileSplit split, int count, int offset) {
  if (!fs::is_directory(dir)) throw ParseError(dir.string(), "not a folder of map files");
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.is_regular_file() && isReadableMapFile(entry.path()) &&
        inFileSplit(entry.path().filename().string(), split)) {
      files.push_back(entry.path().lexically_normal());
    }
  }
  std::sort(files.begin(), files.end());
  const std::size_t skipped = std::min(files.size(), static_cast<std::size_t>(std::max(offset, 0)));
  files.erase(files.begin(), files.begin() + static_cast<std::ptrdiff_t>(skipped));
  if (count > 0 && static_cast<std::size_t>(count) < files.size()) {
    files.resize(static_cast<std::size_t>(count));
  }
  return files;
}

MapFile readMap(const fs::path& path, const MapReadOptions& options) {
  options.validate();
  return downsampled(readAsStored(path, options), options.downsample);
}

OccupancyGrid readTruthMap(const fs::path& path, const MapReadOptions& options) {
  return toTruth(readMap(path, options).cells);
}

void writeMap(const fs::path& path, const Grid<CellState>& cells, const RosMetadata& ros) {
  switch (writeFormatOf(path)) {
    case Format::MovingAi:
      writeMovingAiMap(path, cells);
      return;
    case Format::Ros:
      writeRosMap(path, cells, ros);
      return;
    case Format::Image:
    case Format::HouseExpo:  // writeFormatOf never returns it
      break;
  }
  writeGreyImage(path, toGreyLevels(cells));
}

}  // namespace scout::io
