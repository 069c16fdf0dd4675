#include "scout/search/scenario.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>

#include "scout/core/error.hpp"

namespace scout::search {
namespace {

constexpr std::size_t kFieldCount = 9;

std::string_view trimRight(std::string_view s) {
  while (!s.empty() && (s.back() == '\r' || s.back() == ' ' || s.back() == '\t')) {
    s.remove_suffix(1);
  }
  return s;
}

bool isBlank(std::string_view s) { return s.find_first_not_of(" \t\r") == std::string_view::npos; }

class LineParser {
 public:
  LineParser(const std::string& file, std::size_t line) : file_(file), line_(line) {}

  [[noreturn]] void fail(const std::string& what) const { throw ParseError(file_, line_, what); }

  int integer(std::string_view field, const char* name) const {
    int value = 0;
    const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), value);
    if (field.empty() || ec != std::errc{} || end != field.data() + field.size()) {
      fail(std::string("expected an integer ") + name + ", got '" + std::string(field) + "'");
    }
    return value;
  }

  double number(std::string_view field, const char* name) const {
    double value = 0.0;
    const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), value);
    if (field.empty() || ec != std::errc{} || end != field.data() + field.size() ||
        !std::isfinite(value)) {
      fail(std::string("expected a number ") + name + ", got '" + std::string(field) + "'");
    }
    return value;
  }

  void requireCoordinate(int value, int limit, const char* name, const char* size_name) const {
    if (value < 0 || value >= limit) {
      fail(std::string(name) + " = " + std::to_string(value) + " outside [0, " +
           std::to_string(limit) + ") (the map " + size_name + ")");
    }
  }

 private:
  const std::string& file_;
  std::size_t line_;
};

}  // namespace

std::vector<Scenario> readScenarios(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(file, "cannot open scenario file");

  std::vector<Scenario> scenarios;
  std::string text;
  std::size_t line_number = 0;
  std::size_t blank_line = 0;  // first blank line seen, 0 when none yet
  while (std::getline(in, text)) {
    ++line_number;
    const std::string_view line = trimRight(text);
    if (line_number == 1) {
      if (line != "version 1" && line != "version 1.0") {
        throw ParseError(
            file, 1,
            "expected the header 'version 1' or 'version 1.0', got '" + std::string(line) + "'");
      }
      continue;
    }
    if (isBlank(line)) {
      if (blank_line == 0) blank_line = line_number;
      continue;
    }
    const LineParser parser(file, line_number);
    if (blank_line != 0) {
      parser.fail("scenario after the blank line " + std::to_string(blank_line) +
                  " (blank lines are allowed only at the end)");
    }
    std::string_view fields[kFieldCount];
    std::size_t count = 0;
    std::size_t begin = 0;
    for (;;) {
      const std::size_t tab = line.find('\t', begin);
      const std::string_view field =
          line.substr(begin, tab == std::string_view::npos ? std::string_view::npos : tab - begin);
      if (count < kFieldCount) fields[count] = field;
      ++count;
      if (tab == std::string_view::npos) break;
      begin = tab + 1;
    }
    if (count != kFieldCount) {
      parser.fail("expected " + std::to_string(kFieldCount) +
                  " tab-separated fields (bucket, map, width, height, start x, start y, goal x, "
                  "goal y, optimal length), got " +
                  std::to_string(count));
    }
    Scenario s;
    s.line = line_number;
    s.bucket = parser.integer(fields[0], "bucket");
    if (s.bucket < 0) parser.fail("bucket = " + std::to_string(s.bucket) + " is negative");
    s.map = std::string(fields[1]);
    if (s.map.empty()) parser.fail("empty map name");
    s.width = parser.integer(fields[2], "width");
    s.height = parser.integer(fields[3], "height");
    if (s.width <= 0 || s.height <= 0) {
      parser.fail("map size " + std::to_string(s.width) + " x " + std::to_string(s.height) +
                  " is not positive");
    }
    s.start.x = parser.integer(fields[4], "start x");
    s.start.y = parser.integer(fields[5], "start y");
    s.goal.x = parser.integer(fields[6], "goal x");
    s.goal.y = parser.integer(fields[7], "goal y");
    parser.requireCoordinate(s.start.x, s.width, "start x", "width");
    parser.requireCoordinate(s.start.y, s.height, "start y", "height");
    parser.requireCoordinate(s.goal.x, s.width, "goal x", "width");
    parser.requireCoordinate(s.goal.y, s.height, "goal y", "height");
    s.optimal_length = parser.number(fields[8], "optimal length");
    if (s.optimal_length < 0.0) parser.fail("negative optimal length " + std::string(fields[8]));
    scenarios.push_back(std::move(s));
  }
  if (in.bad()) throw ParseError(file, line_number, "read error");
  if (line_number == 0) throw ParseError(file, 1, "empty file: expected the header 'version 1'");
  return scenarios;
}

}  // namespace scout::search
