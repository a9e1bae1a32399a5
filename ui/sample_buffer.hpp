// A bounded, thread-safe hand-over of samples from the simulation thread to the GUI thread.
// The producer appends; the consumer moves everything out on its timer. When the GUI falls
// behind by more than the capacity, the oldest samples are dropped (and counted).
#pragma once

#include <cstddef>
#include <mutex>
#include <span>
#include <vector>

#include "core/sample.hpp"

namespace smarm::ui {

class SampleBuffer {
 public:
  explicit SampleBuffer(std::size_t capacity) : capacity_(capacity) {}

  void push(std::span<const Sample> samples) {
    std::lock_guard lock(mutex_);
    pending_.insert(pending_.end(), samples.begin(), samples.end());
    if (pending_.size() > capacity_) {
      const std::size_t excess = pending_.size() - capacity_;
      pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(excess));
      dropped_ += excess;
    }
  }

  /// Everything pushed since the last call, oldest first.
  std::vector<Sample> take_all() {
    std::vector<Sample> out;
    std::lock_guard lock(mutex_);
    out.swap(pending_);
    return out;
  }

  void clear() {
    std::lock_guard lock(mutex_);
    pending_.clear();
  }

  std::size_t dropped() const {
    std::lock_guard lock(mutex_);
    return dropped_;
  }

 private:
  const std::size_t capacity_;
  mutable std::mutex mutex_;
  std::vector<Sample> pending_;
  std::size_t dropped_ = 0;
};

}  // namespace smarm::ui
