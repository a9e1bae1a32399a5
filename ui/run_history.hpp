// The samples of the current run, kept on the GUI thread for plots, the 3D view and export.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

#include "core/sample.hpp"

namespace smarm::ui {

class RunHistory {
 public:
  /// Keeps at most `capacity` samples (the oldest go first): 2 h at 100 Hz by default.
  explicit RunHistory(std::size_t capacity = 720000) : capacity_(capacity) {}

  void append(const std::vector<Sample>& samples) {
    samples_.insert(samples_.end(), samples.begin(), samples.end());
    if (samples_.size() > capacity_) {
      // Drop a tenth at once, so a full history does not shift every frame.
      const std::size_t drop = samples_.size() - capacity_ + capacity_ / 10;
      samples_.erase(samples_.begin(), samples_.begin() + static_cast<std::ptrdiff_t>(drop));
      trimmed_ = true;
    }
  }
  /// Whether the oldest samples were dropped (the run is longer than the capacity).
  bool trimmed() const { return trimmed_; }
  std::size_t capacity() const { return capacity_; }
  void clear() {
    samples_.clear();
    trimmed_ = false;
  }

  const std::vector<Sample>& samples() const { return samples_; }
  bool empty() const { return samples_.empty(); }
  std::size_t size() const { return samples_.size(); }
  const Sample& latest() const { return samples_.back(); }

  /// Index of the first sample with t ≥ t_s.
  std::size_t lower_index(double t_s) const {
    return static_cast<std::size_t>(
        std::lower_bound(samples_.begin(), samples_.end(), t_s,
                         [](const Sample& s, double t) { return s.t_s < t; }) -
        samples_.begin());
  }

 private:
  std::size_t capacity_;
  std::vector<Sample> samples_;
  bool trimmed_ = false;
};

}  // namespace smarm::ui
