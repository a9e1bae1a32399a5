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

/// keep_block_extremes, onto the end of `kept`.
void append_block_extremes(std::span<const Sample> samples, std::size_t block,
                           std::vector<Sample>& kept) {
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
}

/// Thinning work each appended sample earns, in samples thinned. Between two commits a batch
/// of b samples arrives, and the work then is to thin the next batch (b) and at most once to
/// thin the thinned part again (its share, under 2b + 2 blocks): 5b covers both once a batch
/// is two blocks (kMinCapacity), so a commit normally finds it all done.
constexpr std::size_t kWorkPerSample = 5;

}  // namespace

std::vector<Sample> keep_block_extremes(std::span<const Sample> samples, std::size_t block) {
  std::vector<Sample> kept;
  append_block_extremes(samples, block, kept);
  return kept;
}

RunHistory::RunHistory(std::size_t capacity)
    : capacity_(std::max(capacity, kMinCapacity)), generation_(new_generation()) {}

RunHistory::RunHistory(const RunHistory& other)
    : capacity_(other.capacity_),
      thinned_(other.thinned_),
      thinned_size_(other.thinned_size_),
      coarser_(other.coarser_),
      coarsened_(other.coarsened_),
      coarsening_(other.coarsening_),
      whole_size_(other.whole_size_),
      staged_chunks_(other.staged_chunks_),
      credit_(other.credit_),
      generation_(new_generation()) {
  chunks_.reserve(other.chunks_.size() - other.first_chunk_);
  for (std::size_t c = other.first_chunk_; c < other.chunks_.size(); ++c) {
    chunks_.push_back(std::make_unique<SampleChunk>(*other.chunks_[c]));
  }
}

RunHistory& RunHistory::operator=(const RunHistory& other) {
  // Copy, then swap in: a failed copy leaves this history as it was.
  if (this != &other) *this = RunHistory(other);
  return *this;
}

RunHistory::RunHistory(RunHistory&& other) noexcept
    : capacity_(other.capacity_),
      thinned_(std::move(other.thinned_)),
      thinned_size_(other.thinned_size_),
      coarser_(std::move(other.coarser_)),
      coarsened_(other.coarsened_),
      coarsening_(other.coarsening_),
      chunks_(std::move(other.chunks_)),
      first_chunk_(other.first_chunk_),
      whole_size_(other.whole_size_),
      staged_chunks_(other.staged_chunks_),
      spare_(std::move(other.spare_)),
      credit_(other.credit_),
      generation_(other.generation_) {
  other.clear();
}

RunHistory& RunHistory::operator=(RunHistory&& other) noexcept {
  if (this != &other) {
    capacity_ = other.capacity_;
    thinned_ = std::move(other.thinned_);
    thinned_size_ = other.thinned_size_;
    coarser_ = std::move(other.coarser_);
    coarsened_ = other.coarsened_;
    coarsening_ = other.coarsening_;
    chunks_ = std::move(other.chunks_);
    first_chunk_ = other.first_chunk_;
    whole_size_ = other.whole_size_;
    staged_chunks_ = other.staged_chunks_;
    spare_ = std::move(other.spare_);
    credit_ = other.credit_;
    generation_ = other.generation_;
    other.clear();
  }
  return *this;
}

RunHistory::~RunHistory() = default;

void RunHistory::append(std::span<const Sample> samples) {
  if (!samples.empty() && (holds(&samples.front()) || holds(&samples.back()))) {
    // Its own samples: copied first, for a commit lets their chunk go and reuses it.
    const std::vector<Sample> copy(samples.begin(), samples.end());
    append(std::span<const Sample>(copy));
    return;
  }
  while (!samples.empty()) {
    // A piece at a time, each filling the last chunk at most, so a commit comes as soon as
    // the whole part is full.
    const std::size_t n = std::min(samples.size(), kBlock - whole_size_ % kBlock);
    push_piece(samples.first(n));
    samples = samples.subspan(n);
  }
}

void RunHistory::append(const SampleView& samples) {
  const std::vector<Sample> copy = samples.copy();
  append(std::span<const Sample>(copy));
}

void RunHistory::clear() {
  thinned_.clear();
  thinned_size_ = 0;
  coarser_.clear();
  coarsened_ = 0;
  coarsening_ = false;
  chunks_.clear();
  first_chunk_ = 0;
  whole_size_ = 0;
  staged_chunks_ = 0;
  spare_.clear();
  credit_ = 0;
  generation_ = new_generation();
}

std::size_t RunHistory::held_samples() const {
  return (chunks_.size() - first_chunk_ + spare_.size()) * kBlock + thinned_.capacity() +
         coarser_.capacity();
}

std::size_t RunHistory::lower_index(double t_s) const {
  const SampleView s = samples();
  return std::lower_bound(s.begin(), s.end(), t_s,
                          [](const Sample& x, double t) { return x.t_s < t; })
      .index();
}

std::size_t RunHistory::batch_chunks() const {
  // A tenth of the capacity at a time, so the indices do not change at every frame (a plot
  // caches its buckets by index).
  return std::max<std::size_t>(1, capacity_ / 10 / kBlock);
}

void RunHistory::push_piece(std::span<const Sample> piece) {
  if (whole_size_ % kBlock == 0) {  // the last chunk is full (or there is none)
    if (spare_.empty()) {
      chunks_.push_back(std::make_unique<SampleChunk>());
    } else {
      chunks_.push_back(std::move(spare_.back()));
      spare_.pop_back();
    }
  }
  std::copy(piece.begin(), piece.end(),
            chunks_.back()->begin() + static_cast<std::ptrdiff_t>(whole_size_ % kBlock));
  whole_size_ += piece.size();
  credit_ += kWorkPerSample * piece.size();
  while (credit_ >= kBlock && work_one()) credit_ -= kBlock;
  // Nothing to do now: no saving up for a burst later.
  credit_ = std::min(credit_, kBlock);
  if (whole_size_ > whole_capacity()) commit();
}

bool RunHistory::work_one() {
  // First the thinned part thinned again, if the next commit needs it; then the next batch of
  // whole samples thinned after it.
  if (coarsening_ && coarsened_ < thinned_size_) {
    if (coarser_.capacity() < thinned_share()) coarser_.reserve(thinned_share());
    const std::size_t n = std::min(kBlock, thinned_size_ - coarsened_);
    append_block_extremes(std::span(thinned_).subspan(coarsened_, n), kBlock, coarser_);
    coarsened_ += n;
    return true;
  }
  const std::size_t batch = batch_chunks();
  // Only chunks the next commit lets go: a short run thins nothing.
  const bool due = whole_size_ + batch * kBlock > whole_capacity();
  if (due && staged_chunks_ < batch && (staged_chunks_ + 1) * kBlock <= whole_size_) {
    std::vector<Sample>& into = coarsening_ ? coarser_ : thinned_;
    if (into.capacity() < thinned_share()) into.reserve(thinned_share());
    append_block_extremes(*chunks_[first_chunk_ + staged_chunks_], kBlock, into);
    ++staged_chunks_;
    return true;
  }
  return false;
}

void RunHistory::commit() {
  // What the appends left undone (one large append; the least capacity): done now.
  while (work_one()) {
  }
  if (coarsening_) {
    thinned_.swap(coarser_);
    coarser_.clear();
    coarsened_ = 0;
  }
  thinned_size_ = thinned_.size();
  // The batch's chunks go, a pointer each; the rest stay where they are.
  const std::size_t batch = batch_chunks();
  for (std::size_t c = 0; c < batch; ++c) spare_.push_back(std::move(chunks_[first_chunk_ + c]));
  first_chunk_ += batch;
  whole_size_ -= batch * kBlock;
  staged_chunks_ = 0;
  if (first_chunk_ >= chunks_.size() - first_chunk_) {
    chunks_.erase(chunks_.begin(), chunks_.begin() + static_cast<std::ptrdiff_t>(first_chunk_));
    first_chunk_ = 0;
  }
  // The next commit adds at most a batch's extremes: if they would not fit in the share, the
  // thinned part is thinned again before it (to a tenth or less: kBlock ≥ 10 × kMaxKeptPerBlock).
  coarsening_ = thinned_size_ + batch * kMaxKeptPerBlock > thinned_share();
  generation_ = new_generation();
}

bool RunHistory::holds(const Sample* p) const {
  const std::less<const Sample*> before;
  auto within = [&](const Sample* first, std::size_t n) {
    return n > 0 && !before(p, first) && before(p, first + n);
  };
  if (within(thinned_.data(), thinned_.size()) || within(coarser_.data(), coarser_.size())) {
    return true;
  }
  for (const auto* pool : {&chunks_, &spare_}) {
    for (const auto& c : *pool) {
      if (c && within(c->data(), kBlock)) return true;
    }
  }
  return false;
}

}  // namespace smarm
