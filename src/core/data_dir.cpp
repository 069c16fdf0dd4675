#include "scout/core/data_dir.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <system_error>

namespace scout {
namespace {

// <dir>/share/scout in `dir` or one of the four folders above it.
std::optional<std::filesystem::path> shareAbove(std::filesystem::path dir) {
  namespace fs = std::filesystem;
  std::error_code error;
  for (int up = 0; up <= 4 && !dir.empty(); ++up) {
    const fs::path candidate = dir / SCOUT_SHARE_SUBDIR;
    if (fs::is_directory(candidate, error)) return candidate.lexically_normal();
    if (dir == dir.parent_path()) break;
    dir = dir.parent_path();
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::filesystem::path> shareDir() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("SCOUT_SHARE_DIR"); env != nullptr && *env != '\0') {
    return fs::path(env);
  }
  std::error_code error;
  // The file this code was loaded from: the tool, or the Python extension
  // module (build/python/scout/ finds build/share/scout, and an installed
  // <prefix>/lib/python3.11/dist-packages/scout/ finds <prefix>/share/scout).
  Dl_info info{};
  if (dladdr(reinterpret_cast<const void*>(&shareDir), &info) != 0 && info.dli_fname != nullptr) {
    const fs::path object = fs::absolute(fs::path(info.dli_fname), error);
    if (!error) {
      if (auto found = shareAbove(object.parent_path())) return found;
    }
  }
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  if (error) return std::nullopt;
  return shareAbove(exe.parent_path());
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
