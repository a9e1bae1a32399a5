// The kept samples of a RunHistory read in time order by index, without copying them: a
// contiguous run (the thinned older part) followed by whole samples stored in fixed chunks, so
// the history can drop its oldest whole samples a chunk at a time instead of moving the rest.
#pragma once

#include <array>
#include <compare>
#include <cstddef>
#include <iterator>
#include <memory>
#include <vector>

#include "core/sim/sample.hpp"

namespace smarm {

/// Whole samples are stored this many to a chunk (a power of two: the index splits with a
/// shift and a mask).
inline constexpr std::size_t kSampleChunk = 512;
using SampleChunk = std::array<Sample, kSampleChunk>;

/// A read-only window onto a history's samples: `head_size` contiguous samples, then
/// `chunked_size` samples in chunks (all full but the last). Valid until the history changes
/// (an append, a clear); indices mean the same while the history's generation() does.
class SampleView {
 public:
  class iterator;

  SampleView() = default;
  SampleView(const Sample* head, std::size_t head_size, const std::unique_ptr<SampleChunk>* chunks,
             std::size_t chunked_size)
      : head_(head), head_size_(head_size), chunks_(chunks), chunked_size_(chunked_size) {}

  std::size_t size() const { return head_size_ + chunked_size_; }
  bool empty() const { return size() == 0; }
  const Sample& operator[](std::size_t i) const {
    if (i < head_size_) return head_[i];
    i -= head_size_;
    return (*chunks_[i / kSampleChunk])[i % kSampleChunk];
  }
  const Sample& front() const { return (*this)[0]; }
  const Sample& back() const { return (*this)[size() - 1]; }

  iterator begin() const;
  iterator end() const;

  /// Samples [first, last) copied out, for what needs them in one piece (a figure, a lesson's
  /// expectation).
  std::vector<Sample> copy(std::size_t first, std::size_t last) const;
  std::vector<Sample> copy() const { return copy(0, size()); }

 private:
  const Sample* head_ = nullptr;
  std::size_t head_size_ = 0;
  const std::unique_ptr<SampleChunk>* chunks_ = nullptr;
  std::size_t chunked_size_ = 0;
};

/// A random-access iterator over a SampleView; it holds a copy of the view, so it outlives a
/// temporary view (not the history's next change).
class SampleView::iterator {
 public:
  using iterator_concept = std::random_access_iterator_tag;
  using iterator_category = std::random_access_iterator_tag;
  using value_type = Sample;
  using difference_type = std::ptrdiff_t;
  using pointer = const Sample*;
  using reference = const Sample&;

  iterator() = default;
  iterator(const SampleView& view, std::size_t i) : view_(view), i_(i) {}

  reference operator*() const { return view_[i_]; }
  pointer operator->() const { return &view_[i_]; }
  reference operator[](difference_type n) const { return view_[offset(n)]; }

  iterator& operator++() {
    ++i_;
    return *this;
  }
  iterator operator++(int) {
    iterator was = *this;
    ++i_;
    return was;
  }
  iterator& operator--() {
    --i_;
    return *this;
  }
  iterator operator--(int) {
    iterator was = *this;
    --i_;
    return was;
  }
  iterator& operator+=(difference_type n) {
    i_ = offset(n);
    return *this;
  }
  iterator& operator-=(difference_type n) {
    i_ = offset(-n);
    return *this;
  }
  friend iterator operator+(iterator it, difference_type n) { return it += n; }
  friend iterator operator+(difference_type n, iterator it) { return it += n; }
  friend iterator operator-(iterator it, difference_type n) { return it -= n; }
  friend difference_type operator-(const iterator& a, const iterator& b) {
    return static_cast<difference_type>(a.i_) - static_cast<difference_type>(b.i_);
  }
  friend bool operator==(const iterator& a, const iterator& b) { return a.i_ == b.i_; }
  friend std::strong_ordering operator<=>(const iterator& a, const iterator& b) {
    return a.i_ <=> b.i_;
  }

  /// The index in the view.
  std::size_t index() const { return i_; }

 private:
  std::size_t offset(difference_type n) const {
    return static_cast<std::size_t>(static_cast<difference_type>(i_) + n);
  }

  SampleView view_;
  std::size_t i_ = 0;
};

inline SampleView::iterator SampleView::begin() const { return {*this, 0}; }
inline SampleView::iterator SampleView::end() const { return {*this, size()}; }

inline std::vector<Sample> SampleView::copy(std::size_t first, std::size_t last) const {
  return {begin() + static_cast<std::ptrdiff_t>(first),
          begin() + static_cast<std::ptrdiff_t>(last)};
}

static_assert(std::random_access_iterator<SampleView::iterator>);

}  // namespace smarm
