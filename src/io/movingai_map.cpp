#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "file_access.hpp"
#include "scout/core/error.hpp"
#include "scout/io/map_file.hpp"
#include "text_reader.hpp"

namespace scout::io {

namespace {

using detail::inQuotes;

constexpr std::string_view kPassable = ".GS";
constexpr std::string_view kBlocked = "@OTW";

// Reads Moving AI's four header lines and the rows after them, keeping the
// file name and line count together for error messages.
class MovingAiParser {
 public:
  MovingAiParser(std::string file, std::string_view text) : file_(std::move(file)), lines_(text) {}

  Grid<CellState> parse() {
    expectWords({"type", "octile"}, "'type octile'");
    const std::uint64_t height = sizeField("height");
    const std::uint64_t width = sizeField("width");
    // Checked before anything is allocated, and on the width's line because
    // only there are both sizes known.
    if (const auto why = detail::tooManyCells(width, height)) fail(*why);
    expectWords({"map"}, "'map'");
    const std::vector<std::string_view> rows = readRows(width, height);
    expectOnlyBlankLinesLeft(height);
    return toGrid(rows, static_cast<int>(width), static_cast<int>(height));
  }

 private:
  std::string_view nextLine(const std::string& expected) {
    const auto line = lines_.next();
    if (!line) {
      fail(lines_.lineNumber() + 1, "expected " + expected + ", found the end of the file");
    }
    return *line;
  }

  void expectWords(const std::vector<std::string_view>& words, const std::string& expected) {
    const std::string_view line = nextLine(expected);
    if (detail::splitWords(line) != words) fail("expected " + expected + ", got " + inQuotes(line));
  }

  std::uint64_t sizeField(std::string_view keyword) {
    const std::string expected = "'" + std::string(keyword) + " N' with N a positive integer";
    const std::string_view line = nextLine(expected);
    const auto words = detail::splitWords(line);
    const auto value = words.size() == 2 ? detail::parseUnsigned(words[1]) : std::nullopt;
    if (!value || words[0] != keyword || *value == 0) {
      fail("expected " + expected + ", got " + inQuotes(line));
    }
    return *value;
  }

  // Rows are views into the file's bytes, so a header that claims more rows than
  // the file holds fails here, before any grid is allocated.
  std::vector<std::string_view> readRows(std::uint64_t width, std::uint64_t height) {
    std::vector<std::string_view> rows;
    for (std::uint64_t y = 0; y < height; ++y) {
      const auto row = lines_.next();
      if (!row) {
        fail(lines_.lineNumber() + 1, "expected " + std::to_string(height) +
                                          " map rows (the height), found only " +
                                          std::to_string(y));
      }
      checkRow(*row, width);
      rows.push_back(*row);
    }
    return rows;
  }

  void checkRow(std::string_view row, std::uint64_t width) {
    if (row.size() != width) {
      fail("map row has " + std::to_string(row.size()) + " characters, expected " +
           std::to_string(width) + " (the width)");
    }
    const std::size_t bad = row.find_first_not_of(std::string(kPassable) + std::string(kBlocked));
    if (bad != std::string_view::npos) {
      fail("column " + std::to_string(bad + 1) + ": unexpected character " +
           inQuotes(row.substr(bad, 1)) +
           ", expected one of . G S (passable) or @ O T W (blocked)");
    }
  }

  void expectOnlyBlankLinesLeft(std::uint64_t height) {
    while (const auto line = lines_.next()) {
      if (!detail::isBlank(*line)) {
        fail("unexpected content after the " + std::to_string(height) +
             " map rows (the height): " + inQuotes(*line));
      }
    }
  }

  static Grid<CellState> toGrid(const std::vector<std::string_view>& rows, int width, int height) {
    Grid<CellState> cells(width, height);
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) {
        const char symbol = rows[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)];
        const bool passable = kPassable.find(symbol) != std::string_view::npos;
        cells({x, y}) = passable ? CellState::Free : CellState::Occupied;
      }
    }
    return cells;
  }

  [[noreturn]] void fail(const std::string& what) const { fail(lines_.lineNumber(), what); }
  [[noreturn]] void fail(std::size_t line, const std::string& what) const {
    throw ParseError(file_, line, what);
  }

  std::string file_;
  detail::LineReader lines_;
};

}  // namespace

Grid<CellState> readMovingAiMap(const std::filesystem::path& path) {
  const std::string bytes = detail::readFileBytes(path);
  return MovingAiParser(path.string(), bytes).parse();
}

void writeMovingAiMap(const std::filesystem::path& path, const Grid<CellState>& cells) {
  detail::requireWritable(cells);
  std::string text = "type octile\nheight " + std::to_string(cells.height()) + "\nwidth " +
                     std::to_string(cells.width()) + "\nmap\n";
  text.reserve(text.size() + cells.size() + static_cast<std::size_t>(cells.height()));
  for (int y = 0; y < cells.height(); ++y) {
    for (int x = 0; x < cells.width(); ++x) {
      text += cells({x, y}) == CellState::Free ? '.' : '@';
    }
    text += '\n';
  }
  writeFileAtomically(path, text);
}

}  // namespace scout::io
