#pragma once
/// Private helpers shared by the text parts of the map readers (Moving AI rows,
/// PGM headers): a line reader that knows line numbers and CRLF, strict integer
/// parsing, and quoting of bad input for error messages.

#include <algorithm>
#include <charconv>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace scout::io::detail {

/// Largest grid any reader accepts [cells]: 2^28 keeps a Grid<CellState> under
/// 256 MiB, so a lying size field cannot make a reader exhaust memory.
inline constexpr std::uint64_t kMaxCells = std::uint64_t{1} << 28;

/// Why a width x height image or map is too large to read, or nullopt when it
/// fits in kMaxCells. Safe for any 64-bit sizes (no overflow).
[[nodiscard]] inline std::optional<std::string> tooManyCells(std::uint64_t width,
                                                             std::uint64_t height) {
  if (width <= kMaxCells && height <= kMaxCells && width * height <= kMaxCells) {
    return std::nullopt;
  }
  std::string why = "width " + std::to_string(width) + " x height " + std::to_string(height);
  if (width <= kMaxCells && height <= kMaxCells) why += " = " + std::to_string(width * height);
  return why + " cells exceeds the limit of " + std::to_string(kMaxCells) + " cells";
}

/// ASCII whitespace as the text formats (and netpbm) define it.
[[nodiscard]] inline bool isSpace(char c) noexcept {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

/// Splits a text buffer into lines, counting them from 1. A line ends at "\n";
/// a "\r" before it is dropped, so LF and CRLF files read the same.
class LineReader {
 public:
  explicit LineReader(std::string_view text) noexcept : text_(text) {}

  /// The next line without its terminator, or nullopt at the end of the text.
  std::optional<std::string_view> next() noexcept {
    if (pos_ >= text_.size()) return std::nullopt;
    const std::size_t end = std::min(text_.find('\n', pos_), text_.size());
    std::string_view line = text_.substr(pos_, end - pos_);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos_ = end + 1;
    ++line_;
    return line;
  }

  /// 1-based number of the line last returned (0 before the first).
  [[nodiscard]] std::size_t lineNumber() const noexcept { return line_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t line_ = 0;
};

/// The whitespace-separated words of a line.
[[nodiscard]] inline std::vector<std::string_view> splitWords(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && isSpace(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !isSpace(line[i])) ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

/// True when the text holds only whitespace.
[[nodiscard]] inline bool isBlank(std::string_view text) noexcept {
  for (const char c : text) {
    if (!isSpace(c)) return false;
  }
  return true;
}

/// The unsigned decimal integer spelled by the whole of `text` (digits only: no
/// sign, no spaces), or nullopt when it is not one or does not fit 64 bits.
[[nodiscard]] inline std::optional<std::uint64_t> parseUnsigned(std::string_view text) noexcept {
  if (text.empty() || text.front() < '0' || text.front() > '9') return std::nullopt;
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc{} || end != text.data() + text.size()) return std::nullopt;
  return value;
}

/// `text` in single quotes for an error message, cut to a readable length and
/// with control bytes escaped, so binary garbage cannot mangle the message.
[[nodiscard]] inline std::string inQuotes(std::string_view text) {
  constexpr std::size_t kMaxShown = 40;
  std::string out = "'";
  for (std::size_t i = 0; i < text.size() && i < kMaxShown; ++i) {
    const auto byte = static_cast<unsigned char>(text[i]);
    if (byte >= 0x20 && byte < 0x7f) {
      out += static_cast<char>(byte);
    } else {
      constexpr char kHex[] = "0123456789abcdef";
      out += "\\x";
      out += kHex[byte >> 4];
      out += kHex[byte & 0xf];
    }
  }
  if (text.size() > kMaxShown) out += "...";
  return out + "'";
}

}  // namespace scout::io::detail
