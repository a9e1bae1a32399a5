// The samples of the current run, kept in bounded memory for plots, the 3D view and export.
//
// The latest samples are kept whole. When the history passes its capacity, the oldest whole
// samples are thinned to the extremes of each block (keep_block_extremes), and the thinned
// part is thinned again when it passes its share: memory stays bounded however long the run,
// and every logged quantity keeps its least and greatest value over the whole run, so a plot
// of the history has the envelope of the run (docs/performance.md, "Memory").
//
// The thinning is done a block at a time as samples arrive, out of sight, and shown at once
// when the whole part is full: no append moves the whole part or thins more than a few blocks
// (the window appends a frame at a time on its GUI thread), and the indices of kept samples
// change only then, a tenth of the capacity apart.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "core/sim/sample.hpp"
#include "core/sim/sample_view.hpp"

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
  /// The block keep_block_extremes thins by: at least ten times the samples it can keep. It
  /// is the chunk whole samples are stored in, so the oldest go a chunk at a time.
  static constexpr std::size_t kBlock = kSampleChunk;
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
  ~RunHistory();

  /// Appends samples, in time order after those kept. The work is a few blocks' thinning per
  /// block appended, whatever the history holds (one huge append is thinned at once).
  void append(std::span<const Sample> samples);
  /// Appends a view's samples (this history's own among them: they are copied first).
  void append(const SampleView& samples);
  void clear();

  /// Every sample kept, in time order: the thinned older part, then the whole latest part.
  SampleView samples() const {
    return {thinned_.data(), thinned_size_, chunks_.data() + first_chunk_, whole_size_};
  }
  /// The latest samples, every one of them as the simulator made it.
  SampleView whole_samples() const {
    return {nullptr, 0, chunks_.data() + first_chunk_, whole_size_};
  }
  /// Whether older samples were thinned (the run is longer than the whole part holds).
  bool thinned() const { return thinned_size_ > 0; }
  std::size_t capacity() const { return capacity_; }
  /// The most whole samples kept; once the history is full, more than this less a tenth of
  /// the capacity.
  std::size_t whole_capacity() const { return capacity_ - capacity_ / 5; }
  /// The samples the history has room for, used or not (its memory over sizeof(Sample)):
  /// whatever the run's length, at most the capacity and a fifth, plus two blocks.
  std::size_t held_samples() const;

  bool empty() const { return size() == 0; }
  std::size_t size() const { return thinned_size_ + whole_size_; }
  const Sample& latest() const { return samples().back(); }

  /// Index of the first sample with t ≥ t_s.
  std::size_t lower_index(double t_s) const;

  /// Changes whenever a sample already kept may have moved or changed (clear, thinning, a
  /// copy), never on an append that does not fill the whole part, and is never the same for
  /// two histories that differ in a kept sample: what a reader may cache by index is valid
  /// while it stays the same.
  std::uint64_t generation() const { return generation_; }

 private:
  std::size_t batch_chunks() const;
  std::size_t thinned_share() const { return capacity_ / 5; }
  void push_piece(std::span<const Sample> piece);
  bool work_one();
  void commit();
  bool holds(const Sample* p) const;

  std::size_t capacity_;
  /// thinned_[0, thinned_size_) is the thinned part; after it, the next commit's thinned
  /// samples as they are made.
  std::vector<Sample> thinned_;
  std::size_t thinned_size_ = 0;
  /// When coarsening_: the thinned part thinned again (block by block, coarsened_ samples of
  /// it so far), then the next commit's thinned samples; it replaces thinned_ at that commit.
  std::vector<Sample> coarser_;
  std::size_t coarsened_ = 0;
  bool coarsening_ = false;
  /// The whole samples: chunks_[first_chunk_, end), the last one filled to whole_size_.
  std::vector<std::unique_ptr<SampleChunk>> chunks_;
  std::size_t first_chunk_ = 0;
  std::size_t whole_size_ = 0;
  /// Whole chunks from the first already thinned for the next commit.
  std::size_t staged_chunks_ = 0;
  /// Chunks let go at a commit, kept for the samples to come.
  std::vector<std::unique_ptr<SampleChunk>> spare_;
  /// Work earned by the samples appended and not yet spent, in samples thinned.
  std::size_t credit_ = 0;
  std::uint64_t generation_;
};

}  // namespace smarm
