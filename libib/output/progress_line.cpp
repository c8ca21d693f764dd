#include "output/progress_line.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <unistd.h>

namespace ib {
namespace {

std::string duration(double s) {
  if (!(s >= 0.0) || s > 1.0e7) return "--:--:--";
  const auto t = static_cast<long>(s + 0.5);
  return fmt::format("{:02d}:{:02d}:{:02d}", t / 3600, (t / 60) % 60, t % 60);
}

}  // namespace

bool stderr_is_terminal() { return isatty(fileno(stderr)) != 0; }

ProgressLine::ProgressLine(bool enabled, std::int64_t first_step, std::int64_t last_step,
                           double end_time)
    : enabled_(enabled), first_(first_step), last_(last_step), end_time_(end_time),
      start_(Clock::now()), last_draw_(start_) {}

ProgressLine::~ProgressLine() { finish(); }

void ProgressLine::update(std::int64_t step, double time) {
  if (!enabled_) return;
  const auto now = Clock::now();
  if (drawn_ && now - last_draw_ < std::chrono::milliseconds(250) && step != last_) return;
  last_draw_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double done = static_cast<double>(step - first_);
  const double rate = elapsed > 0.0 ? done / elapsed : 0.0;
  const double eta = rate > 0.0 ? static_cast<double>(last_ - step) / rate : -1.0;
  std::fprintf(stderr, "\r  t = %.6g / %.6g s   step %lld / %lld   %.1f steps/s   ETA %s   ",
               time, end_time_, static_cast<long long>(step), static_cast<long long>(last_), rate,
               duration(eta).c_str());
  std::fflush(stderr);
  drawn_ = true;
}

void ProgressLine::finish() {
  if (enabled_ && drawn_) std::fprintf(stderr, "\n");
  drawn_ = false;
}

}  // namespace ib
