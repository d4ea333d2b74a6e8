#include "progress_bar.hpp"

#include <unistd.h>

#include <cstdio>

namespace hierarch::cli {

ProgressBar::ProgressBar() : tty_(isatty(STDERR_FILENO) != 0), start_(std::chrono::steady_clock::now()) {}

void ProgressBar::update(double done, double total) {
  const double fraction = total > 0.0 ? done / total : 1.0;
  const int percent = static_cast<int>(100.0 * fraction + 1e-9);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (tty_) {
    if (percent == last_shown_) return;
    last_shown_ = percent;
    constexpr int kWidth = 40;
    const int filled = static_cast<int>(kWidth * fraction);
    char bar[kWidth + 1];
    for (int i = 0; i < kWidth; ++i) bar[i] = i < filled ? '#' : '.';
    bar[kWidth] = '\0';
    std::fprintf(stderr, "\r[%s] %3d%%  t = %.2f / %.2f s  (%.1f s wall)", bar, percent, done, total, wall);
    std::fflush(stderr);
  } else {
    const int quarter = percent / 25;
    if (quarter == last_shown_) return;
    last_shown_ = quarter;
    std::fprintf(stderr, "progress: %3d%%  t = %.2f / %.2f s  (%.1f s wall)\n", quarter * 25, done, total, wall);
  }
}

void ProgressBar::finish() {
  if (tty_ && last_shown_ >= 0) std::fprintf(stderr, "\n");
}

}  // namespace hierarch::cli
