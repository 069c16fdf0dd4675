#pragma once
// Progress of a sweep: a bar redrawn in place with rate and ETA on a terminal,
// plain lines (about every 10 % or 30 s) in logs.

#include <chrono>
#include <cstddef>
#include <iosfwd>
#include <string>

namespace scout::experiment {

class Progress {
 public:
  /// `bar`: redraw one line in place; else print plain lines. `out` may be null.
  Progress(std::ostream* out, bool bar, std::size_t total, std::string label);
  /// Records the counts; redraws when enough time has passed (or `force`).
  void update(std::size_t done, std::size_t failed, bool force = false);
  /// Final redraw and newline.
  void finish();

 private:
  void draw();

  using Clock = std::chrono::steady_clock;
  std::ostream* out_;
  bool bar_;
  std::size_t total_;
  std::string label_;
  std::size_t done_ = 0;
  std::size_t failed_ = 0;
  Clock::time_point start_;
  Clock::time_point last_draw_;
  std::size_t last_line_done_ = 0;
  bool drawn_ = false;
};

/// "1:05:03", "4:07" or "12 s".
std::string formatDuration(double seconds);

}  // namespace scout::experiment
