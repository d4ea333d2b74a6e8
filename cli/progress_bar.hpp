#pragma once
// Progress of a long run on stderr: a one-line bar redrawn in place when
// stderr is a terminal, else a line at every quarter.
#include <chrono>

namespace hierarch::cli {

class ProgressBar {
 public:
  ProgressBar();
  void update(double done, double total);
  /// Ends the line of the bar.
  void finish();

 private:
  bool tty_;
  int last_shown_ = -1;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace hierarch::cli
