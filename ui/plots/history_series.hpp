// A window onto a run's history as the (x, y) points a Qwt curve draws, without copying the
// samples, decimated to about a bucket a pixel column where the window is long
// (docs/performance.md, "The plots").
#pragma once

#include <qwt_series_data.h>
#include <QPointF>
#include <QRectF>
#include <array>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <vector>

#include "core/sim/run_history.hpp"

namespace smarm::ui {

/// Samples [begin, end) of a RunHistory as points (x, y) of two of their fields. A range
/// longer than the budget's whole_up_to is decimated by buckets of consecutive samples, each
/// giving (in order) its samples of least and greatest x and y: at most four points a
/// bucket, and no extreme ever dropped (a one-sample spike stays on the plot). The buckets
/// are aligned on the history's own indices and a power of two wide, so as the range slides
/// or grows a full bucket's points stay the same: they are kept from one set_range() to the
/// next (while the history's generation holds) and only the buckets new to the range are
/// read. Needs no QApplication.
class HistorySeries : public QwtSeriesData<QPointF> {
 public:
  struct Budget {
    std::size_t whole_up_to;  ///< A range this short is drawn whole.
    std::size_t buckets;      ///< About this many buckets (between half and all of it).
  };

  /// Points (s.*x, s.*y) of the samples of `history`, which must outlive the series.
  HistorySeries(const RunHistory* history, double Sample::*x, double Sample::*y);

  /// Shows samples [begin, end) (clamped to an empty range when end < begin).
  void set_range(std::size_t begin, std::size_t end, const Budget& budget);

  size_t size() const override { return count_; }
  QPointF sample(size_t i) const override;
  /// The points drawn with a finite y (a gap's NaN left out); invalid when there are none.
  QRectF boundingRect() const override { return rect_; }
  /// The greatest y drawn; 0 without points.
  double max_y() const { return rect_.isValid() ? rect_.bottom() : 0.0; }
  /// The time of point i, s.
  double t(size_t i) const { return history_->samples()[at(i)].t_s; }

 private:
  /// A bucket's samples to draw, in order; a bucket with no finite y is a gap (NaN).
  struct Picks {
    std::array<std::size_t, 4> index{};
    std::uint8_t count = 0;
    bool gap = false;
  };

  Picks pick(std::size_t b, std::size_t e) const;
  const Picks& cached(std::size_t k);
  void add(const Picks& p);
  void extend(const QPointF& p);
  std::size_t at(std::size_t i) const { return decimated_ ? index_[i] : begin_ + i; }

  const RunHistory* history_;
  double Sample::*x_;
  double Sample::*y_;
  std::size_t begin_ = 0;
  std::size_t end_ = 0;
  std::size_t count_ = 0;
  bool decimated_ = false;
  std::vector<std::size_t> index_;  ///< The samples drawn, when decimated.
  std::array<double, 4> bounds_{};  ///< x0, x1, y0, y1 of the points drawn.
  QRectF rect_;
  // Full buckets' points from the last ranges: buckets cache_first_, cache_first_ + 1, …
  std::deque<Picks> cache_;
  std::size_t cache_first_ = 0;
  std::size_t width_ = 0;
  std::uint64_t generation_ = 0;
};

}  // namespace smarm::ui
