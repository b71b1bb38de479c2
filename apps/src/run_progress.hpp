#pragma once
// Progress of a long command on stderr: a bar redrawn in place on a terminal, a line every
// few seconds of wall time otherwise (logs, CI), nothing when quiet.

#include <chrono>
#include <string>

namespace sumonav::cli {

class RunProgress {
 public:
  /// `total_s`: the span of the positions update() receives (study::progress_span_s).
  RunProgress(double total_s, bool quiet);
  /// The position reached and the work units stored; redraws at most a few times a second.
  void update(double position_s, std::size_t units_stored);
  /// Ends the bar (a newline on a terminal).
  void finish(std::size_t units_stored);
  /// Before a line of text: ends a bar drawn in place on a terminal, so the text starts on a
  /// line of its own (the next update draws the bar again below it).
  void break_line();

 private:
  void draw(double fraction, std::size_t units_stored, bool final);
  double total_s_;
  bool quiet_;
  bool terminal_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_;
  bool bar_drawn_ = false;  // a bar without its newline is on the terminal
};

}  // namespace sumonav::cli
