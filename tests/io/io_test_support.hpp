#pragma once
/// Helpers for the io tests: a scratch folder per test, file I/O, ASCII-art grids,
/// capture of ParseError messages, and a tiny PNG encoder (stored deflate blocks)
/// so tests can make PNGs of any colour type without an image library.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "scout/core/error.hpp"
#include "scout/grid/grid.hpp"
#include "support/temp_dir.hpp"

namespace scout::io::test {

namespace fs = std::filesystem;

/// The shared public data (movingai/, rosmaps/).
inline fs::path dataDir() { return fs::path(SCOUT_DATA_DIR); }

/// A fresh folder under the system temp folder, removed with everything in it.
using TempDir = scout::testing::TempDir;

inline void writeBytes(const fs::path& path, std::string_view bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  ASSERT_TRUE(out.good()) << path;
}

inline std::string readBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Names in a folder, to check that no temporary file was left behind.
inline std::vector<std::string> listFolder(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder)) {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

/// A grid from ASCII art: '.' Free, '#' Occupied, '?' Unknown.
inline Grid<CellState> gridFromAscii(const std::vector<std::string>& rows) {
  Grid<CellState> grid(static_cast<int>(rows.front().size()), static_cast<int>(rows.size()));
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      const char c = rows[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)];
      grid({x, y}) = c == '.'   ? CellState::Free
                     : c == '#' ? CellState::Occupied
                                : CellState::Unknown;
    }
  }
  return grid;
}

/// Cells of each state: {free, occupied, unknown}.
inline std::array<std::size_t, 3> countStates(const Grid<CellState>& grid) {
  std::array<std::size_t, 3> counts{};
  for (const CellState state : grid) {
    counts[state == CellState::Free ? 0 : state == CellState::Occupied ? 1 : 2] += 1;
  }
  return counts;
}

/// The message of the ParseError that `read` throws; a test failure if it throws
/// nothing or something else.
template <typename Read>
std::string parseErrorOf(const Read& read) {
  try {
    read();
  } catch (const ParseError& error) {
    return error.what();
  } catch (const std::exception& error) {
    ADD_FAILURE() << "expected ParseError, got: " << error.what();
    return {};
  }
  ADD_FAILURE() << "expected ParseError, nothing was thrown";
  return {};
}

/// Passes when `text` contains `part`; the failure shows both.
inline ::testing::AssertionResult contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "expected \"" << part << "\" in \"" << text << "\"";
}

// --- a minimal PNG encoder ------------------------------------------------------

inline std::uint32_t crc32(std::string_view bytes) {
  std::uint32_t crc = 0xffffffffu;
  for (const char c : bytes) {
    crc ^= static_cast<unsigned char>(c);
    for (int bit = 0; bit < 8; ++bit) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

inline void appendBigEndian(std::string& out, std::uint32_t value) {
  for (int shift = 24; shift >= 0; shift -= 8) {
    out += static_cast<char>((value >> shift) & 0xffu);
  }
}

/// One PNG chunk with a correct CRC.
inline std::string pngChunk(std::string_view type, std::string_view data) {
  std::string chunk;
  appendBigEndian(chunk, static_cast<std::uint32_t>(data.size()));
  const std::string body = std::string(type) + std::string(data);
  chunk += body;
  appendBigEndian(chunk, crc32(body));
  return chunk;
}

/// zlib stream of stored (uncompressed) deflate blocks.
inline std::string zlibStored(std::string_view data) {
  std::string out = "\x78\x01";
  std::size_t pos = 0;
  do {
    const std::size_t n = std::min<std::size_t>(data.size() - pos, 65535);
    out += static_cast<char>(pos + n == data.size() ? 1 : 0);
    out += static_cast<char>(n & 0xff);
    out += static_cast<char>(n >> 8);
    out += static_cast<char>(~n & 0xff);
    out += static_cast<char>((~n >> 8) & 0xff);
    out += data.substr(pos, n);
    pos += n;
  } while (pos < data.size());
  std::uint32_t a = 1;
  std::uint32_t b = 0;
  for (const char c : data) {
    a = (a + static_cast<unsigned char>(c)) % 65521;
    b = (b + a) % 65521;
  }
  appendBigEndian(out, (b << 16) | a);
  return out;
}

/// The PNG signature and an IHDR chunk (interlace 0 none, 1 Adam7).
inline std::string pngStart(std::uint32_t width, std::uint32_t height, int bit_depth,
                            int colour_type, int interlace = 0) {
  std::string ihdr;
  appendBigEndian(ihdr, width);
  appendBigEndian(ihdr, height);
  ihdr += static_cast<char>(bit_depth);
  ihdr += static_cast<char>(colour_type);
  ihdr += std::string(2, '\0');  // compression, filter
  ihdr += static_cast<char>(interlace);
  return std::string("\x89PNG\r\n\x1a\n") + pngChunk("IHDR", ihdr);
}

/// A PNG with the given IHDR fields and rows (unfiltered; for Adam7, the rows
/// of every non-empty pass in order); `palette` (RGB triples) is written as PLTE
/// when not empty.
inline std::string makePng(std::uint32_t width, std::uint32_t height, int bit_depth,
                           int colour_type, const std::vector<std::string>& rows,
                           std::string_view palette = {}, int interlace = 0) {
  std::string raw;
  for (const std::string& row : rows) raw += '\0' + row;  // filter type None
  std::string png = pngStart(width, height, bit_depth, colour_type, interlace);
  if (!palette.empty()) png += pngChunk("PLTE", palette);
  png += pngChunk("IDAT", zlibStored(raw));
  png += pngChunk("IEND", "");
  return png;
}

}  // namespace scout::io::test
