#include "app/smarm/progress.hpp"

#include <unistd.h>

#include <cstdio>

#include "core/base/text.hpp"

namespace smarm::cli {

RunProgress::RunProgress(double total_s)
    : total_s_(total_s), start_(std::chrono::steady_clock::now()), tty_(isatty(2) != 0) {}

RunProgress::~RunProgress() {
  if (shown_ && tty_) std::fprintf(stderr, "\n");
}

void RunProgress::at(double t_s) {
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (wall < 2.0) return;
  const int percent = static_cast<int>(100.0 * t_s / total_s_);
  if (tty_) {
    std::fprintf(stderr, "\rsmarm: t = %s of %s s (%d %%), %.0f s so far", num(t_s).c_str(),
                 num(total_s_).c_str(), percent, wall);
  } else if (percent >= last_percent_ + 10) {
    std::fprintf(stderr, "smarm: t = %s of %s s (%d %%)\n", num(t_s).c_str(), num(total_s_).c_str(),
                 percent);
    last_percent_ = percent;
  } else {
    return;
  }
  shown_ = true;
  std::fflush(stderr);
}

SweepProgress::SweepProgress() : tty_(isatty(fileno(stderr)) != 0) {}

void SweepProgress::operator()(std::size_t done, std::size_t total, std::size_t failed) {
  if (tty_) {
    const int width = 30;
    const int filled = static_cast<int>(width * done / total);
    std::fprintf(stderr, "\r[%.*s%.*s] %zu/%zu runs, %zu failed", filled,
                 "##############################", width - filled, "------------------------------",
                 done, total, failed);
    if (done == total) std::fprintf(stderr, "\n");
  } else {
    const std::size_t percent = done * 100 / total;
    if (percent >= last_percent_ + 10 || done == total) {
      last_percent_ = percent;
      std::fprintf(stderr, "sweep: %zu/%zu runs done, %zu failed\n", done, total, failed);
    }
  }
  std::fflush(stderr);
}

}  // namespace smarm::cli
