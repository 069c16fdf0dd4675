#pragma once
// The libFuzzer side of a target: a private folder per process (removed at
// exit) with the fixtures a reader needs, the input written to a file in it,
// and the reader called with only scout::Error allowed out. Any other
// exception reaches std::terminate, which libFuzzer reports as a crash.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

#include "scout/core/error.hpp"

namespace scout::fuzz {

/// The process's folder, made on first use and removed when the process exits.
inline const std::filesystem::path& workDir() {
  static const std::filesystem::path dir = [] {
    std::string pattern = (std::filesystem::temp_directory_path() / "scout-fuzz-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) std::abort();
    std::atexit([] {
      std::error_code ignored;
      std::filesystem::remove_all(workDir(), ignored);
    });
    return std::filesystem::path(pattern);
  }();
  return dir;
}

inline void writeFile(const std::filesystem::path& path, const std::uint8_t* data,
                      std::size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!out) std::abort();
}

/// Writes the input to workDir() / name and reads it with `read`.
template <typename Read>
int runOne(const std::uint8_t* data, std::size_t size, const char* name, Read read) {
  const std::filesystem::path path = workDir() / name;
  writeFile(path, data, size);
  try {
    read(path);
  } catch (const scout::Error&) {
    // The expected outcome for bad input.
  }
  return 0;
}

}  // namespace scout::fuzz
