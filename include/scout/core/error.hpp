#pragma once
/// Project errors. Expected outcomes (no path, episode failed) are values; these
/// exceptions are for misuse and bad input, and their messages say what is wrong.

#include <cstddef>
#include <sstream>
#include <stdexcept>
#include <string>

namespace scout {

/// Base of every error scout throws on purpose.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A parameter outside its allowed range. The message names the parameter,
/// the value given and the range allowed.
class ParameterError : public Error {
 public:
  ParameterError(const std::string& name, const std::string& value, const std::string& allowed)
      : Error("invalid parameter " + name + " = " + value + ": expected " + allowed), name_(name) {}
  [[nodiscard]] const std::string& name() const noexcept { return name_; }

 private:
  std::string name_;
};

/// Malformed input data. The message is "FILE:LINE: what was expected" (or
/// "FILE: byte OFFSET: ..." for binary formats).
class ParseError : public Error {
 public:
  ParseError(const std::string& file, std::size_t line, const std::string& what)
      : Error(file + ":" + std::to_string(line) + ": " + what), file_(file), line_(line) {}
  struct ByteOffset {
    std::size_t value;
  };
  ParseError(const std::string& file, ByteOffset offset, const std::string& what)
      : Error(file + ": byte " + std::to_string(offset.value) + ": " + what),
        file_(file),
        line_(0) {}
  /// Errors about the file as a whole (missing, unreadable).
  ParseError(const std::string& file, const std::string& what)
      : Error(file + ": " + what), file_(file), line_(0) {}
  [[nodiscard]] const std::string& file() const noexcept { return file_; }
  /// 1-based line, or 0 when the error has no line.
  [[nodiscard]] std::size_t line() const noexcept { return line_; }

 private:
  std::string file_;
  std::size_t line_;
};

/// A number as a person writes it: 0.25, 1e+06, 12 (not 0.250000).
template <typename T>
std::string formatNumber(T value) {
  std::ostringstream out;
  out.precision(10);
  out << value;
  return out.str();
}

/// Throws ParameterError unless lo <= value <= hi.
template <typename T>
void requireInRange(const std::string& name, T value, T lo, T hi) {
  if (!(value >= lo && value <= hi)) {
    throw ParameterError(name, formatNumber(value),
                         "a value in [" + formatNumber(lo) + ", " + formatNumber(hi) + "]");
  }
}

/// Throws ParameterError unless a buffer or array holds `expected` values.
inline void requireSize(const std::string& name, std::size_t got, std::size_t expected) {
  if (got != expected) {
    throw ParameterError(name, std::to_string(got) + " values",
                         std::to_string(expected) + " values");
  }
}

}  // namespace scout
