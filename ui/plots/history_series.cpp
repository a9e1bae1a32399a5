#include "ui/plots/history_series.hpp"

#include <algorithm>
#include <cmath>

namespace smarm::ui {

HistorySeries::HistorySeries(const RunHistory* history, double Sample::*x, double Sample::*y)
    : history_(history), x_(x), y_(y) {}

void HistorySeries::set_range(std::size_t begin, std::size_t end, const Budget& budget) {
  begin_ = begin;
  end_ = std::max(begin, end);
  index_.clear();
  const std::size_t n = end_ - begin_;
  bounds_ = {1e300, -1e300, 1e300, -1e300};
  if (n <= budget.whole_up_to) {
    decimated_ = false;
    count_ = n;
    for (std::size_t i = 0; i < count_; ++i) {
      const QPointF p = sample(i);
      if (std::isfinite(p.y())) extend(p);
    }
  } else {
    decimated_ = true;
    std::size_t width = 1;
    while (width * std::max<std::size_t>(budget.buckets, 1) < n) width *= 2;
    if (width != width_ || history_->generation() != generation_) {
      cache_.clear();
      width_ = width;
      generation_ = history_->generation();
    }
    // Buckets [first, last) lie whole in the range; the parts before and after are read
    // afresh (they grow as the range moves).
    const std::size_t first = (begin_ + width - 1) / width;
    const std::size_t last = end_ / width;
    if (first >= last) {
      add(pick(begin_, end_));
    } else {
      if (begin_ < first * width) add(pick(begin_, first * width));
      for (std::size_t k = first; k < last; ++k) add(cached(k));
      if (last * width < end_) add(pick(last * width, end_));
      // Only the buckets in the range stay cached.
      while (!cache_.empty() && cache_first_ < first) {
        cache_.pop_front();
        ++cache_first_;
      }
      while (!cache_.empty() && cache_first_ + cache_.size() > last) cache_.pop_back();
    }
    count_ = index_.size();
  }
  const auto& [x0, x1, y0, y1] = bounds_;
  rect_ = count_ && x0 <= x1 ? QRectF(x0, y0, x1 - x0, y1 - y0) : QRectF(1, 1, -2, -2);
}

QPointF HistorySeries::sample(size_t i) const {
  const Sample& s = history_->samples()[at(i)];
  return {s.*x_, s.*y_};
}

HistorySeries::Picks HistorySeries::pick(std::size_t b, std::size_t e) const {
  const auto& s = history_->samples();
  std::array<std::size_t, 4> p{b, b, b, b};  // least x, greatest x, least y, greatest y
  bool any = false;
  for (std::size_t i = b; i < e; ++i) {
    const double x = s[i].*x_, y = s[i].*y_;
    if (!std::isfinite(y)) continue;
    if (!any) {
      p = {i, i, i, i};
      any = true;
      continue;
    }
    if (x < s[p[0]].*x_) p[0] = i;
    if (x > s[p[1]].*x_) p[1] = i;
    if (y < s[p[2]].*y_) p[2] = i;
    if (y > s[p[3]].*y_) p[3] = i;
  }
  Picks out;
  if (!any) {
    out.index[0] = b;
    out.count = 1;
    out.gap = true;
    return out;
  }
  std::sort(p.begin(), p.end());
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (k > 0 && p[k] == p[k - 1]) continue;
    out.index[out.count++] = p[k];
  }
  return out;
}

// Bucket k (of width_), from the cache or read now.
const HistorySeries::Picks& HistorySeries::cached(std::size_t k) {
  if (!cache_.empty() && (k + 1 < cache_first_ || k > cache_first_ + cache_.size())) {
    cache_.clear();  // a jump (scrubbing): start afresh there
  }
  if (cache_.empty()) {
    cache_first_ = k;
    cache_.push_back(pick(k * width_, (k + 1) * width_));
  } else if (k < cache_first_) {
    cache_.push_front(pick(k * width_, (k + 1) * width_));
    cache_first_ = k;
  } else if (k == cache_first_ + cache_.size()) {
    cache_.push_back(pick(k * width_, (k + 1) * width_));
  }
  return cache_[k - cache_first_];
}

void HistorySeries::add(const Picks& p) {
  const auto& s = history_->samples();
  for (std::uint8_t k = 0; k < p.count; ++k) {
    index_.push_back(p.index[k]);
    if (!p.gap) extend({s[p.index[k]].*x_, s[p.index[k]].*y_});
  }
}

void HistorySeries::extend(const QPointF& p) {
  auto& [x0, x1, y0, y1] = bounds_;
  x0 = std::min(x0, p.x());
  x1 = std::max(x1, p.x());
  y0 = std::min(y0, p.y());
  y1 = std::max(y1, p.y());
}

}  // namespace smarm::ui
