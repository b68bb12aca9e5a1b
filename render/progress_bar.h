// Terminal progress bar with ETA on stderr; silent when stderr is not a terminal.
#pragma once

#include <chrono>
#include <string>

namespace vmsim::render {

class ProgressBar {
 public:
  // `total` work units (frames, runs, ...). Draws to `fd` (default stderr) only if isatty(fd)
  // (so fd = -1 turns it off).
  ProgressBar(long total, std::string label, int fd = 2);
  ~ProgressBar();
  // `done` units finished so far (0..total); redraws at most every 100 ms.
  void update(long done);
  // Draws the final state and ends the line; idempotent, also called by the destructor.
  void finish();
  bool enabled() const { return enabled_; }

  // One line of text (no '\r'/'\n'): "label [#####-----]  50%  5/10  ETA 0:03".
  // elapsed_s: seconds since start; `bar_width` characters between the brackets.
  static std::string formatLine(const std::string& label, long done, long total, double elapsed_s, int bar_width = 30,
                                bool finished = false);

 private:
  void draw(bool finished);

  long total_;
  long done_ = 0;
  std::string label_;
  int fd_;
  bool enabled_;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
};

}  // namespace vmsim::render
