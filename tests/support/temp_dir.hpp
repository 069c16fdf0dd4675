#pragma once
// The one way tests get a folder to write in: a fresh, uniquely named folder
// under the system's temporary directory (mkdtemp), removed with everything in
// it when the object goes away. Two runs of the suite at once never share one.

#include <unistd.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>

namespace scout::testing {

class TempDir {
 public:
  /// `label` goes into the name (scout-LABEL-XXXXXX), to tell leftovers apart.
  explicit TempDir(const std::string& label = "test") {
    std::string pattern =
        (std::filesystem::temp_directory_path() / ("scout-" + label + "-XXXXXX")).string();
    if (::mkdtemp(pattern.data()) == nullptr) {
      throw std::runtime_error("cannot create a temporary folder " + pattern);
    }
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  [[nodiscard]] const std::filesystem::path& path() const noexcept { return path_; }
  [[nodiscard]] std::filesystem::path operator/(const std::string& name) const {
    return path_ / name;
  }

 private:
  std::filesystem::path path_;
};

/// A folder for the whole test process (fixtures shared by several tests),
/// removed when the process exits.
inline const TempDir& processTempDir() {
  static const TempDir dir("process");
  return dir;
}

}  // namespace scout::testing
