#pragma once
// The results database of a `scout reproduce` target: the file asked for, or a
// temporary one (with its WAL files) removed on exit.
#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace scout::cli {

class ResultsFile {
 public:
  /// `path` empty: a temporary file named STEM-PID.sqlite.
  ResultsFile(const std::string& path, const std::string& stem)
      : path_(path), temporary_(path.empty()) {
    if (temporary_) {
      path_ = std::filesystem::temp_directory_path() /
              (stem + "-" + std::to_string(::getpid()) + ".sqlite");
      removeFiles();
    }
  }
  ~ResultsFile() {
    if (temporary_) removeFiles();
  }
  ResultsFile(const ResultsFile&) = delete;
  ResultsFile& operator=(const ResultsFile&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  void removeFiles() const {
    std::error_code ec;
    for (const char* suffix : {"", "-wal", "-shm"}) {
      std::filesystem::remove(path_.string() + suffix, ec);
    }
  }
  std::filesystem::path path_;
  bool temporary_;
};

}  // namespace scout::cli
