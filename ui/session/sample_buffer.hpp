// A bounded, thread-safe hand-over of samples from the simulation thread to the GUI thread.
// The producer appends; the consumer moves everything out on its timer. When the GUI falls
// behind by more than the capacity, the oldest samples are dropped (and counted). Only the
// producer clears it, when a new run starts; each batch says which run it belongs to.
#pragma once

#include <cstddef>
#include <cstdint>
#include <mutex>
#include <span>
#include <vector>

#include "core/sim/sample.hpp"

namespace smarm::ui {

class SampleBuffer {
 public:
  explicit SampleBuffer(std::size_t capacity) : capacity_(capacity) {}

  /// What the consumer takes: samples of one run, oldest first.
  struct Batch {
    std::uint64_t run = 0;  ///< Which run they belong to (see start_run()).
    std::vector<Sample> samples;
  };

  void push(std::span<const Sample> samples) {
    std::lock_guard lock(mutex_);
    pending_.insert(pending_.end(), samples.begin(), samples.end());
    if (pending_.size() > capacity_) {
      const std::size_t excess = pending_.size() - capacity_;
      pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(excess));
      dropped_ += excess;
    }
  }

  /// The producer starts a new run (a reset, a scenario loaded): what is pending belongs to
  /// the old one and goes. The consumer learns of it from the run number of the next batch,
  /// so no sample of the new run is lost however the two threads interleave.
  void start_run() {
    std::lock_guard lock(mutex_);
    pending_.clear();
    ++run_;
  }

  /// Everything pushed since the last call, with the run it belongs to.
  Batch take_all() {
    Batch out;
    std::lock_guard lock(mutex_);
    out.run = run_;
    out.samples.swap(pending_);
    return out;
  }

  std::uint64_t run() const {
    std::lock_guard lock(mutex_);
    return run_;
  }

  std::size_t dropped() const {
    std::lock_guard lock(mutex_);
    return dropped_;
  }

 private:
  const std::size_t capacity_;
  mutable std::mutex mutex_;
  std::vector<Sample> pending_;
  std::uint64_t run_ = 0;
  std::size_t dropped_ = 0;
};

}  // namespace smarm::ui
