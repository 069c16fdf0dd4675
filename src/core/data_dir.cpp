#include "scout/core/data_dir.hpp"

#include <cstdlib>
#include <system_error>

namespace scout {

std::optional<std::filesystem::path> shareDir() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("SCOUT_SHARE_DIR"); env != nullptr && *env != '\0') {
    return fs::path(env);
  }
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  if (error) return std::nullopt;
  fs::path dir = exe.parent_path();
  for (int up = 0; up <= 4 && !dir.empty(); ++up) {
    const fs::path candidate = dir / SCOUT_SHARE_SUBDIR;
    if (fs::is_directory(candidate, error)) return candidate.lexically_normal();
    if (dir == dir.parent_path()) break;
    dir = dir.parent_path();
  }
  return std::nullopt;
}

std::optional<std::filesystem::path> shippedFile(const std::filesystem::path& relative) {
  const std::optional<std::filesystem::path> dir = shareDir();
  if (!dir) return std::nullopt;
  std::error_code error;
  const std::filesystem::path file = *dir / relative;
  if (!std::filesystem::exists(file, error)) return std::nullopt;
  // Through the build tree's links, the file's own path (as printed and
  // recorded, the same as without them).
  std::filesystem::path real = std::filesystem::weakly_canonical(file, error);
  return error ? file : real;
}

}  // namespace scout
