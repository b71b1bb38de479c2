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

void RunProgress::update(double t_s, std::size_t drives_done) {
  last_t_s_ = t_s;
  if (quiet_) return;
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_).count();
  if (since < (terminal_ ? 0.25 : 10.0)) return;
  last_ = now;
  draw(total_s_ > 0.0 ? std::clamp(t_s / total_s_, 0.0, 1.0) : 0.0, drives_done, false);
}

void RunProgress::finish(std::size_t drives_done) {
  if (quiet_) return;
  draw(1.0, drives_done, true);
}

void RunProgress::break_line() {
  if (!bar_drawn_) return;
  std::fputc('\n', stderr);
  bar_drawn_ = false;
}

void RunProgress::draw(double fraction, std::size_t drives_done, bool final) {
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (terminal_) {
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(fraction * kWidth + 0.5);
    std::fprintf(stderr, "\r[%-*.*s] %5.1f %%  traffic %7.0f s  %zu drives done  %6.1f s elapsed%s", kWidth, filled,
                 "##############################", 100.0 * fraction, last_t_s_, drives_done, wall, final ? "\n" : "");
    bar_drawn_ = !final;
  } else {
    std::fprintf(stderr, "progress: %5.1f %% of the traffic (%.0f s simulated), %zu drives done, %.1f s elapsed\n",
                 100.0 * fraction, last_t_s_, drives_done, wall);
  }
  std::fflush(stderr);
}

}  // namespace sumonav::cli
