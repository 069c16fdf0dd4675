#include "progress.hpp"

#include <cmath>
#include <cstdio>
#include <ostream>

namespace scout::experiment {

std::string formatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = std::lround(seconds);
  char buffer[32];
  if (s < 60) {
    std::snprintf(buffer, sizeof buffer, "%ld s", s);
  } else if (s < 3600) {
    std::snprintf(buffer, sizeof buffer, "%ld:%02ld", s / 60, s % 60);
  } else {
    std::snprintf(buffer, sizeof buffer, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  }
  return buffer;
}

Progress::Progress(std::ostream* out, bool bar, std::size_t total, std::string label)
    : out_(out),
      bar_(bar),
      total_(total),
      label_(std::move(label)),
      start_(Clock::now()),
      last_draw_(start_) {}

void Progress::update(std::size_t done, std::size_t failed, bool force) {
  done_ = done;
  failed_ = failed;
  if (out_ == nullptr) return;
  const auto now = Clock::now();
  if (bar_) {
    if (force || !drawn_ || now - last_draw_ >= std::chrono::milliseconds(200)) draw();
    return;
  }
  // Lines: at every tenth of the work, or every 30 s while it is slow.
  const std::size_t step = std::max<std::size_t>(1, total_ / 10);
  if (force || done_ >= last_line_done_ + step ||
      (done_ > last_line_done_ && now - last_draw_ >= std::chrono::seconds(30))) {
    last_line_done_ = done_;
    draw();
  }
}

void Progress::draw() {
  const auto now = Clock::now();
  last_draw_ = now;
  drawn_ = true;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double rate = elapsed > 0 ? static_cast<double>(done_) / elapsed : 0;
  const double eta = rate > 0 ? static_cast<double>(total_ - done_) / rate
                              : std::numeric_limits<double>::quiet_NaN();
  const double fraction =
      total_ == 0 ? 1.0 : static_cast<double>(done_) / static_cast<double>(total_);
  char stats[160];
  std::snprintf(stats, sizeof stats, "%zu/%zu %5.1f %%  %.1f episodes/s  %s %s%s", done_, total_,
                100 * fraction, rate, done_ == total_ ? "took" : "ETA",
                formatDuration(done_ == total_ ? elapsed : eta).c_str(),
                failed_ > 0 ? ("  (" + std::to_string(failed_) + " failed)").c_str() : "");
  if (bar_) {
    constexpr int kWidth = 28;
    const int filled = static_cast<int>(std::floor(fraction * kWidth));
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(kWidth, '.');
    *out_ << '\r' << label_ << " [" << bar << "] " << stats << "\x1b[K" << std::flush;
  } else {
    *out_ << label_ << ": " << stats << '\n' << std::flush;
  }
}

void Progress::finish() {
  if (out_ == nullptr) return;
  if (bar_) {
    draw();
    *out_ << '\n' << std::flush;
  } else if (done_ != last_line_done_ || !drawn_) {
    last_line_done_ = done_;
    draw();
  }
}

}  // namespace scout::experiment
