// How far a long command has got, on standard error: a line that updates on a terminal,
// otherwise a line every 10 %.
#pragma once

#include <chrono>
#include <cstddef>

namespace smarm::cli {

/// A run's simulated time against its duration; quiet for runs that end within two seconds
/// of wall-clock time.
class RunProgress {
 public:
  explicit RunProgress(double total_s);
  ~RunProgress();
  RunProgress(const RunProgress&) = delete;
  RunProgress& operator=(const RunProgress&) = delete;
  /// The run has reached t_s, s.
  void at(double t_s);

 private:
  double total_s_;
  std::chrono::steady_clock::time_point start_;
  bool tty_;
  bool shown_ = false;
  int last_percent_ = 0;
};

/// A sweep's finished runs: a bar on a terminal, otherwise a line every 10 % and at the end.
class SweepProgress {
 public:
  SweepProgress();
  /// `done` of `total` runs have finished, `failed` of them with an error.
  void operator()(std::size_t done, std::size_t total, std::size_t failed);
  /// Whether standard error is a terminal (then the bar's line is still open).
  bool tty() const { return tty_; }

 private:
  bool tty_;
  std::size_t last_percent_ = 0;
};

}  // namespace smarm::cli
