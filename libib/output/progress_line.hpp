#pragma once
// The progress line on a terminal: simulated time, steps per second and the time left,
// redrawn in place at most a few times a second. Silent when stderr is not a terminal.

#include <chrono>
#include <cstdint>

namespace ib {

class ProgressLine {
 public:
  // enabled: draw at all (the driver passes isatty(stderr) && !quiet).
  ProgressLine(bool enabled, std::int64_t first_step, std::int64_t last_step, double end_time);
  ~ProgressLine();  // ends the line
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  void update(std::int64_t step, double time);
  void finish();

 private:
  using Clock = std::chrono::steady_clock;
  bool enabled_;
  bool drawn_ = false;
  std::int64_t first_, last_;
  double end_time_;
  Clock::time_point start_, last_draw_;
};

// True when the standard error stream is a terminal.
bool stderr_is_terminal();

}  // namespace ib
