#include "core/sim/run_history.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>

namespace smarm {
namespace {

/// The value of channel `c` of a sample: a logged field (after t), then a controller state.
double channel(const Sample& s, std::size_t c) {
  constexpr std::size_t kFields = kSampleFields.size() - 1;
  return c < kFields ? s.*(kSampleFields[c + 1].member) : s.controller_state[c - kFields];
}

/// A generation no history has had yet (histories live on several threads' stacks).
std::uint64_t new_generation() {
  static std::atomic<std::uint64_t> next{1};
  return next.fetch_add(1, std::memory_order_relaxed);
}

}  // namespace

std::vector<Sample> keep_block_extremes(std::span<const Sample> samples, std::size_t block) {
  std::vector<Sample> kept;
  if (block == 0) block = 1;
  std::vector<std::size_t> picks;
  picks.reserve(kMaxKeptPerBlock);
  for (std::size_t begin = 0; begin < samples.size(); begin += block) {
    const std::size_t end = std::min(samples.size(), begin + block);
    picks.assign({begin, end - 1});
    for (std::size_t c = 0; c < kExtremeChannels; ++c) {
      std::size_t lo = end, hi = end;
      for (std::size_t i = begin; i < end; ++i) {
        const double v = channel(samples[i], c);
        if (std::isnan(v)) continue;
        if (lo == end || v < channel(samples[lo], c)) lo = i;
        if (hi == end || v > channel(samples[hi], c)) hi = i;
      }
      if (lo != end) picks.push_back(lo);
      if (hi != end) picks.push_back(hi);
    }
    std::sort(picks.begin(), picks.end());
    picks.erase(std::unique(picks.begin(), picks.end()), picks.end());
    for (std::size_t i : picks) kept.push_back(samples[i]);
  }
  return kept;
}

RunHistory::RunHistory(std::size_t capacity)
    : capacity_(std::max(capacity, kMinCapacity)), generation_(new_generation()) {}

RunHistory::RunHistory(const RunHistory& other)
    : capacity_(other.capacity_),
      samples_(other.samples_),
      whole_begin_(other.whole_begin_),
      generation_(new_generation()) {}

RunHistory& RunHistory::operator=(const RunHistory& other) {
  // Copy, then swap in: a failed copy leaves this history as it was.
  if (this != &other) *this = RunHistory(other);
  return *this;
}

RunHistory::RunHistory(RunHistory&& other) noexcept
    : capacity_(other.capacity_),
      samples_(std::move(other.samples_)),
      whole_begin_(other.whole_begin_),
      generation_(other.generation_) {
  other.clear();
}

RunHistory& RunHistory::operator=(RunHistory&& other) noexcept {
  if (this != &other) {
    capacity_ = other.capacity_;
    samples_ = std::move(other.samples_);
    whole_begin_ = other.whole_begin_;
    generation_ = other.generation_;
    other.clear();
  }
  return *this;
}

void RunHistory::append(std::span<const Sample> samples) {
  const std::less<const Sample*> before;
  if (!samples.empty() && !before(samples.data(), samples_.data()) &&
      before(samples.data(), samples_.data() + samples_.size())) {
    // Its own samples: copied first, for the vector may move them.
    const std::vector<Sample> copy(samples.begin(), samples.end());
    append(copy);
    return;
  }
  const std::size_t needed = samples_.size() + samples.size();
  if (needed > samples_.capacity() && needed > kBlock * 8) {
    // Past a few thousand samples, room for the whole capacity at once (address space: the
    // pages are touched as samples arrive). Doubling a vector of hundreds of thousands of
    // samples copies them all, a pause of a tenth of a second in the window.
    samples_.reserve(std::max(needed, capacity_ + capacity_ / 10));
  }
  samples_.insert(samples_.end(), samples.begin(), samples.end());
  if (samples_.size() - whole_begin_ > whole_capacity()) thin();
}

void RunHistory::clear() {
  samples_.clear();
  whole_begin_ = 0;
  generation_ = new_generation();
}

void RunHistory::thin() {
  // A tenth of the capacity more than needed at once, so a full history does not thin (and
  // shift) at every frame.
  const std::size_t whole = samples_.size() - whole_begin_;
  const std::size_t chunk = std::min(whole, whole - whole_capacity() + capacity_ / 10);
  const auto last = samples_.begin() + static_cast<std::ptrdiff_t>(whole_begin_ + chunk);
  const std::vector<Sample> thinned =
      keep_block_extremes(std::span(samples_).subspan(whole_begin_, chunk), kBlock);
  if (whole_begin_ + thinned.size() <= capacity_ / 5) {
    // Mostly: the thinned part grows by the chunk's extremes, where the chunk was.
    std::copy(thinned.begin(), thinned.end(),
              samples_.begin() + static_cast<std::ptrdiff_t>(whole_begin_));
    whole_begin_ += thinned.size();
  } else {
    // Over its share, the thinned part is thinned again, coarser; each pass keeps at most a
    // tenth of it (kBlock ≥ 10 × kMaxKeptPerBlock), and its share is several blocks.
    std::vector<Sample> older(samples_.begin(),
                              samples_.begin() + static_cast<std::ptrdiff_t>(whole_begin_));
    older.insert(older.end(), thinned.begin(), thinned.end());
    while (older.size() > capacity_ / 5) older = keep_block_extremes(older, kBlock);
    std::copy(older.begin(), older.end(), samples_.begin());
    whole_begin_ = older.size();
  }
  // The newer samples moved down once, after the thinned part: the vector shrinks, nothing is
  // reallocated.
  const auto kept_end =
      std::move(last, samples_.end(), samples_.begin() + static_cast<std::ptrdiff_t>(whole_begin_));
  samples_.erase(kept_end, samples_.end());
  generation_ = new_generation();
}

std::size_t RunHistory::lower_index(double t_s) const {
  return static_cast<std::size_t>(
      std::lower_bound(samples_.begin(), samples_.end(), t_s,
                       [](const Sample& s, double t) { return s.t_s < t; }) -
      samples_.begin());
}

}  // namespace smarm
