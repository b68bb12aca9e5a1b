#include "render/progress_bar.h"

#include <cmath>
#include <cstdio>

#include <unistd.h>

namespace vmsim::render {
namespace {

std::string formatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "--:--";
  const long s = std::lround(seconds);
  char text[32];
  if (s >= 3600) {
    std::snprintf(text, sizeof(text), "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  } else {
    std::snprintf(text, sizeof(text), "%ld:%02ld", s / 60, s % 60);
  }
  return text;
}

}  // namespace

ProgressBar::ProgressBar(long total, std::string label, int fd)
    : total_(total),
      label_(std::move(label)),
      fd_(fd),
      enabled_(isatty(fd) == 1),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

ProgressBar::~ProgressBar() { finish(); }

std::string ProgressBar::formatLine(const std::string& label, long done, long total, double elapsed_s, int bar_width,
                                    bool finished) {
  const double fraction =
      total > 0 ? std::fmin(1.0, std::fmax(0.0, static_cast<double>(done) / static_cast<double>(total))) : 1.0;
  const int filled = static_cast<int>(fraction * bar_width);
  std::string line = label.empty() ? std::string() : label + " ";
  line += '[';
  line += std::string(static_cast<std::size_t>(filled), '#');
  line += std::string(static_cast<std::size_t>(bar_width - filled), '-');
  line += ']';
  char numbers[96];
  std::snprintf(numbers, sizeof(numbers), " %3d%%  %ld/%ld  ", static_cast<int>(std::floor(fraction * 100.0)), done,
                total);
  line += numbers;
  if (finished) {
    line += "took " + formatDuration(elapsed_s);
  } else {
    const double eta = done > 0 ? elapsed_s * static_cast<double>(total - done) / static_cast<double>(done) : NAN;
    line += "ETA " + formatDuration(eta);
  }
  return line;
}

void ProgressBar::update(long done) {
  done_ = done;
  if (!enabled_ || finished_) return;
  const auto now = std::chrono::steady_clock::now();
  if (done < total_ && now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  draw(false);
}

void ProgressBar::finish() {
  if (finished_) return;
  finished_ = true;
  if (!enabled_) return;
  draw(true);
  (void)!::write(fd_, "\n", 1);
}

void ProgressBar::draw(bool finished) {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  // '\r' returns to the line start, "\x1b[K" clears what a longer previous line left.
  const std::string text = "\r" + formatLine(label_, done_, total_, elapsed, 30, finished) + "\x1b[K";
  (void)!::write(fd_, text.data(), text.size());
}

}  // namespace vmsim::render
