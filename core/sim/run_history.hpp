// The samples of the current run, kept in bounded memory for plots, the 3D view and export.
//
// The latest samples are kept whole. When the history passes its capacity, the oldest whole
// samples are thinned to the extremes of each block (keep_block_extremes), and the thinned
// part is thinned again when it passes its share: memory stays bounded however long the run,
// and every logged quantity keeps its least and greatest value over the whole run, so a plot
// of the history has the envelope of the run (docs/performance.md, "Memory").
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/sim/sample.hpp"

namespace smarm {

/// In each block of `block` consecutive samples (the last may be shorter), the samples that
/// carry its first and last time and, for every logged quantity (kSampleFields and the
/// controller's states, NaN ignored), its least and greatest value; in time order, each kept
/// sample once. The least and greatest value of each quantity over any run of whole blocks is
/// therefore kept, and thinning the result again keeps them too (the extremes of a union are
/// among its parts' extremes). At most kMaxKeptPerBlock samples a block.
std::vector<Sample> keep_block_extremes(std::span<const Sample> samples, std::size_t block);

/// Quantities keep_block_extremes looks at: every field but t, and the controller's states.
inline constexpr std::size_t kExtremeChannels = kSampleFields.size() - 1 + kMaxControllerStates;
/// First, last, and a least and a greatest for each channel.
inline constexpr std::size_t kMaxKeptPerBlock = 2 + 2 * kExtremeChannels;

class RunHistory {
 public:
  /// The block keep_block_extremes thins by: at least ten times the samples it can keep.
  static constexpr std::size_t kBlock = 512;
  static_assert(kBlock >= 10 * kMaxKeptPerBlock);

  /// The least capacity: the thinned part's share is then several blocks, which thinning
  /// again always shrinks.
  static constexpr std::size_t kMinCapacity = 20 * kBlock;

  /// Keeps at most `capacity` samples (at least kMinCapacity): 2 h at 100 Hz by default. Of
  /// them at most a fifth are the thinned older part.
  explicit RunHistory(std::size_t capacity = 720000);
  /// A copy goes its own way from here: it has a generation of its own.
  RunHistory(const RunHistory& other);
  RunHistory& operator=(const RunHistory& other);
  /// The one moved from is left empty, with a new generation.
  RunHistory(RunHistory&& other) noexcept;
  RunHistory& operator=(RunHistory&& other) noexcept;

  void append(std::span<const Sample> samples);
  void clear();

  /// Every sample kept, in time order: the thinned older part, then the whole latest part.
  const std::vector<Sample>& samples() const { return samples_; }
  /// The latest samples, every one of them as the simulator made it.
  std::span<const Sample> whole_samples() const {
    return std::span(samples_).subspan(whole_begin_);
  }
  /// Whether older samples were thinned (the run is longer than the capacity).
  bool thinned() const { return whole_begin_ > 0; }
  std::size_t capacity() const { return capacity_; }
  /// The most whole samples kept once the history is full.
  std::size_t whole_capacity() const { return capacity_ - capacity_ / 5; }

  bool empty() const { return samples_.empty(); }
  std::size_t size() const { return samples_.size(); }
  const Sample& latest() const { return samples_.back(); }

  /// Index of the first sample with t ≥ t_s.
  std::size_t lower_index(double t_s) const;

  /// Changes whenever a sample already kept may have moved or changed (clear, thinning, a
  /// copy), never on an append, and is never the same for two histories that differ in a
  /// kept sample: what a reader may cache by index is valid while it stays the same.
  std::uint64_t generation() const { return generation_; }

 private:
  void thin();

  std::size_t capacity_;
  std::vector<Sample> samples_;
  std::size_t whole_begin_ = 0;  ///< samples_[whole_begin_, end) are whole.
  std::uint64_t generation_;
};

}  // namespace smarm
