#pragma once
/// Private helpers shared by every map reader and writer: whole-file reads with
/// a clear error for a missing file (atomic writes: scout/io/atomic_file.hpp).
/// Defined in map_file.cpp.

#include <filesystem>
#include <string>
#include <string_view>

#include "scout/core/error.hpp"
#include "scout/grid/grid.hpp"
#include "scout/io/atomic_file.hpp"

namespace scout::io::detail {

/// The whole content of a file. Throws ParseError naming the file when it is
/// missing, not a regular file, unreadable, or larger than any map can be.
[[nodiscard]] std::string readFileBytes(const std::filesystem::path& path);

/// The file's extension in lower case, with its dot (".png"), for format dispatch.
[[nodiscard]] std::string lowerExtension(const std::filesystem::path& path);

/// Throws ParameterError for an empty grid: no map format can hold one, and a
/// written file must read back.
template <typename T>
void requireWritable(const Grid<T>& grid) {
  if (grid.empty()) {
    throw ParameterError("grid size",
                         std::to_string(grid.width()) + " x " + std::to_string(grid.height()),
                         "at least 1 x 1 cells");
  }
}

}  // namespace scout::io::detail
