#include "run_progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace sumonav::cli {

RunProgress::RunProgress(double total_s, bool quiet)
    : total_s_(total_s),
      quiet_(quiet),
      terminal_(isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

void RunProgress::update(double position_s, std::size_t units_stored) {
  if (quiet_) return;
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_).count();
  if (since < (terminal_ ? 0.25 : 10.0)) return;
  last_ = now;
  draw(total_s_ > 0.0 ? std::clamp(position_s / total_s_, 0.0, 1.0) : 0.0, units_stored, false);
}

void RunProgress::finish(std::size_t units_stored) {
  if (quiet_) return;
  draw(1.0, units_stored, true);
}

void RunProgress::break_line() {
  if (!bar_drawn_) return;
  std::fputc('\n', stderr);
  bar_drawn_ = false;
}

void RunProgress::draw(double fraction, std::size_t units_stored, bool final) {
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  // The position runs over every traffic seed's recording and then its replay, so it is no
  // simulated time: only the fraction is shown, with the units actually in the store.
  if (terminal_) {
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(fraction * kWidth + 0.5);
    std::fprintf(stderr, "\r[%-*.*s] %5.1f %%  %zu work units stored  %6.1f s elapsed%s", kWidth, filled,
                 "##############################", 100.0 * fraction, units_stored, wall, final ? "\n" : "");
    bar_drawn_ = !final;
  } else {
    std::fprintf(stderr, "progress: %5.1f %%, %zu work units stored, %.1f s elapsed\n", 100.0 * fraction, units_stored,
                 wall);
  }
  std::fflush(stderr);
}

}  // namespace sumonav::cli
