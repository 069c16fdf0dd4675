#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "channel_sums.hpp"
#include "file_access.hpp"
#include "scout/core/error.hpp"
#include "scout/io/map_file.hpp"
#include "text_reader.hpp"

namespace scout::io {

namespace fs = std::filesystem;

namespace {

using detail::inQuotes;

// yaml-cpp counts lines from 0 and marks synthesised nodes with -1.
std::size_t lineOf(const YAML::Mark& mark) {
  return mark.line < 0 ? 0 : static_cast<std::size_t>(mark.line) + 1;
}

YAML::Node loadYaml(const std::string& file, const std::string& text) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& error) {
    const std::string what = "invalid YAML: " + error.msg;
    if (error.mark.is_null()) throw ParseError(file, what);
    throw ParseError(file, lineOf(error.mark), what);
  }
}

// Reads the map_server keys from a YAML mapping, remembering where the image
// was named for a later "image not found".
class RosYamlParser {
 public:
  RosYamlParser(std::string file, YAML::Node root)
      : file_(std::move(file)), root_(std::move(root)) {}

  RosMetadata parse() {
    if (!root_.IsMap()) {
      fail(root_,
           "expected a YAML mapping with the keys image, resolution, origin, negate, "
           "occupied_thresh and free_thresh");
    }
    RosMetadata ros;
    ros.image = image();
    ros.resolution = number("resolution");
    if (!(ros.resolution > 0)) fail(required("resolution"), "expected resolution > 0 [m / cell]");
    ros.origin = origin();
    ros.negate = negate();
    ros.occupied_thresh = threshold("occupied_thresh");
    ros.free_thresh = threshold("free_thresh");
    if (ros.free_thresh > ros.occupied_thresh) {
      fail(required("free_thresh"), "expected free_thresh <= occupied_thresh (" +
                                        scalarText(required("occupied_thresh")) + "), got " +
                                        scalarText(required("free_thresh")));
    }
    ros.mode = mode();
    return ros;
  }

  [[nodiscard]] std::size_t imageLine() const { return lineOf(root_["image"].Mark()); }

 private:
  YAML::Node required(const char* key) const {
    YAML::Node node = root_[key];
    if (!node.IsDefined()) fail(root_, "missing required key '" + std::string(key) + "'");
    return node;
  }

  std::string image() const {
    const YAML::Node node = required("image");
    if (!node.IsScalar() || node.Scalar().empty()) {
      fail(node, "expected 'image: FILE' naming the map image, got " + inQuotes(scalarText(node)));
    }
    return node.Scalar();
  }

  double number(const char* key) const { return numberIn(required(key), key); }

  double numberIn(const YAML::Node& node, const std::string& what) const {
    double value = 0;
    if (!node.IsScalar() || !YAML::convert<double>::decode(node, value) || !std::isfinite(value)) {
      fail(node, "expected a number for " + what + ", got " + inQuotes(scalarText(node)));
    }
    return value;
  }

  std::array<double, 3> origin() const {
    const YAML::Node node = required("origin");
    if (!node.IsSequence() || node.size() != 3) {
      fail(node, "expected 'origin: [x, y, yaw]' with 3 numbers [m, m, rad]");
    }
    std::array<double, 3> origin{};
    for (std::size_t i = 0; i < origin.size(); ++i) {
      origin[i] = numberIn(node[i], "origin[" + std::to_string(i) + "]");
    }
    return origin;
  }

  // map_server writes 0 or 1; YAML booleans mean the same thing.
  bool negate() const {
    const YAML::Node node = required("negate");
    int value = -1;
    bool flag = false;
    if (node.IsScalar() && YAML::convert<int>::decode(node, value) && (value == 0 || value == 1)) {
      return value == 1;
    }
    if (node.IsScalar() && YAML::convert<bool>::decode(node, flag)) return flag;
    fail(node, "expected 'negate: 0' or 'negate: 1', got " + inQuotes(scalarText(node)));
  }

  double threshold(const char* key) const {
    const double value = number(key);
    if (value < 0 || value > 1) {
      fail(required(key),
           "expected " + std::string(key) + " in [0, 1], got " + scalarText(required(key)));
    }
    return value;
  }

  RosMode mode() const {
    const YAML::Node node = root_["mode"];
    if (!node.IsDefined()) return RosMode::Trinary;
    const std::string text = scalarText(node);
    if (text == "trinary") return RosMode::Trinary;
    if (text == "scale") return RosMode::Scale;
    if (text == "raw") return RosMode::Raw;
    fail(node, "expected mode trinary, scale or raw, got " + inQuotes(text));
  }

  static std::string scalarText(const YAML::Node& node) {
    return node.IsScalar() ? node.Scalar() : "a non-scalar value";
  }

  [[noreturn]] void fail(const YAML::Node& node, const std::string& what) const {
    throw ParseError(file_, std::max<std::size_t>(lineOf(node.Mark()), 1), what);
  }

  std::string file_;
  YAML::Node root_;
};

CellState byThresholds(double p, const RosMetadata& ros) {
  if (p > ros.occupied_thresh) return CellState::Occupied;
  if (p < ros.free_thresh) return CellState::Free;
  return CellState::Unknown;
}

// `level` is the exact channel average (0..255), as map_server computes it.
// Raw images hold map_server's occupancy values directly: 0..100 percent
// occupied; anything above (255 is map_saver's -1) is unknown.
CellState classify(double level, const RosMetadata& ros) {
  const double value = ros.negate ? 255 - level : level;
  if (ros.mode == RosMode::Raw) {
    return value > 100 ? CellState::Unknown : byThresholds(value / 100, ros);
  }
  return byThresholds((255 - value) / 255, ros);
}

// A lookup table over every possible channel sum keeps large maps fast.
Grid<CellState> toCells(const detail::ChannelSums& image, const RosMetadata& ros) {
  std::vector<CellState> state_of(255 * static_cast<std::size_t>(image.channels) + 1);
  for (std::size_t sum = 0; sum < state_of.size(); ++sum) {
    state_of[sum] = classify(static_cast<double>(sum) / image.channels, ros);
  }
  Grid<CellState> cells(image.sums.width(), image.sums.height());
  for (std::size_t i = 0; i < cells.size(); ++i) cells[i] = state_of[image.sums[i]];
  return cells;
}

// Shortest text that reads back as the same double, so output is exact and stable.
std::string formatNumber(double value) {
  std::array<char, 32> text{};
  const auto result = std::to_chars(text.data(), text.data() + text.size(), value);
  return std::string(text.data(), result.ptr);
}

void requireFinite(const std::string& name, double value) {
  if (!std::isfinite(value)) throw ParameterError(name, formatNumber(value), "a finite number");
}

std::string rosYamlText(const std::string& image, const RosMetadata& ros) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "image" << YAML::Value << image;
  out << YAML::Key << "mode" << YAML::Value << "trinary";
  out << YAML::Key << "resolution" << YAML::Value << formatNumber(ros.resolution);
  out << YAML::Key << "origin" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const double value : ros.origin) out << formatNumber(value);
  out << YAML::EndSeq;
  out << YAML::Key << "negate" << YAML::Value << 0;
  out << YAML::Key << "occupied_thresh" << YAML::Value
      << formatNumber(RosMetadata{}.occupied_thresh);
  out << YAML::Key << "free_thresh" << YAML::Value << formatNumber(RosMetadata{}.free_thresh);
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace

MapFile readRosMap(const fs::path& yaml_path) {
  const std::string file = yaml_path.string();
  RosYamlParser parser(file, loadYaml(file, detail::readFileBytes(yaml_path)));
  MapFile map;
  map.ros = parser.parse();
  const fs::path image_path = yaml_path.parent_path() / map.ros.image;
  std::error_code error;
  if (!fs::is_regular_file(image_path, error)) {
    throw ParseError(
        file, parser.imageLine(),
        "image " + inQuotes(map.ros.image) + " not found (looked for " + image_path.string() + ")");
  }
  map.cells = toCells(detail::readChannelSums(image_path), map.ros);
  return map;
}

void writeRosMap(const fs::path& yaml_path, const Grid<CellState>& cells, const RosMetadata& ros) {
  detail::requireWritable(cells);
  if (!(ros.resolution > 0) || !std::isfinite(ros.resolution)) {
    throw ParameterError("resolution", formatNumber(ros.resolution), "a finite number > 0");
  }
  for (std::size_t i = 0; i < ros.origin.size(); ++i) {
    requireFinite("origin[" + std::to_string(i) + "]", ros.origin[i]);
  }
  fs::path image_path = yaml_path;
  image_path.replace_extension(".pgm");
  // Image first: a YAML must never name an image that is not there yet.
  writeGreyImage(image_path, toGreyLevels(cells));
  writeFileAtomically(yaml_path, rosYamlText(image_path.filename().string(), ros));
}

}  // namespace scout::io
