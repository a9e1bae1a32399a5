// HistorySeries, the points a live curve draws from a run's history, checked against the
// samples themselves: whole when short; decimated into power-of-two buckets that each keep
// their least and greatest x and y (docs/performance.md, "The plots"); true to the window as
// it slides and the history thins or clears. Plain data: no QApplication, no display.
#include "ui/plots/history_series.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace smarm::ui {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// t = 0.01 s apart; θ a slow sine with noise, V a faster one.
std::vector<Sample> run(std::size_t n, double t0_s = 0.0, unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.3);
  std::vector<Sample> s(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = t0_s + 0.01 * static_cast<double>(i);
    s[i].t_s = t;
    s[i].theta_deg = 30.0 + 15.0 * std::sin(0.05 * t) + noise(rng);
    s[i].voltage_V = 2.0 + std::sin(0.7 * t) + 0.1 * noise(rng);
  }
  return s;
}

struct Extent {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
};

// The least and greatest time and θ of samples [b, e), NaN θ left out.
template <class Samples>
Extent extent_of(const Samples& s, std::size_t b, std::size_t e) {
  Extent r;
  for (std::size_t i = b; i < e; ++i) {
    if (!std::isfinite(s[i].theta_deg)) continue;
    r.x0 = std::min(r.x0, s[i].t_s);
    r.x1 = std::max(r.x1, s[i].t_s);
    r.y0 = std::min(r.y0, s[i].theta_deg);
    r.y1 = std::max(r.y1, s[i].theta_deg);
  }
  return r;
}

// The sample indices the series draws (each point is a sample: its time says which).
std::vector<std::size_t> drawn(const HistorySeries& series, const std::vector<Sample>& s) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < series.size(); ++i) {
    const auto at = std::lower_bound(s.begin(), s.end(), series.t(i),
                                     [](const Sample& x, double t) { return x.t_s < t; });
    EXPECT_TRUE(at != s.end() && at->t_s == series.t(i));
    out.push_back(static_cast<std::size_t>(at - s.begin()));
  }
  return out;
}

TEST(HistorySeries, AShortRangeIsDrawnWholeWithItsBoundingRect) {
  RunHistory h;
  const std::vector<Sample> s = run(3000);
  h.append(s);
  HistorySeries series(&h, &Sample::t_s, &Sample::theta_deg);
  series.set_range(500, 2500, {4000, 1000});
  ASSERT_EQ(series.size(), 2000u);
  for (std::size_t i = 0; i < series.size(); ++i) {
    EXPECT_EQ(series.sample(i), QPointF(s[500 + i].t_s, s[500 + i].theta_deg));
    EXPECT_EQ(series.t(i), s[500 + i].t_s);
  }
  const Extent e = extent_of(s, 500, 2500);
  EXPECT_EQ(series.boundingRect(), QRectF(e.x0, e.y0, e.x1 - e.x0, e.y1 - e.y0));
  EXPECT_EQ(series.max_y(), e.y1);
}

TEST(HistorySeries, AnEmptyRangeHasNoPointsAndNoBounds) {
  RunHistory h;
  h.append(run(100));
  HistorySeries series(&h, &Sample::t_s, &Sample::theta_deg);
  series.set_range(40, 40, {4000, 1000});
  EXPECT_EQ(series.size(), 0u);
  EXPECT_FALSE(series.boundingRect().isValid());
  EXPECT_EQ(series.max_y(), 0.0);
  series.set_range(60, 20, {4000, 1000});  // end before begin: empty, not a wrap-around
  EXPECT_EQ(series.size(), 0u);
}

// The contract: buckets a power of two wide, aligned on the history's indices, about
// `buckets` of them over the range (between half and all); each draws its samples of least
// and greatest x and y, in order, and nothing else.
TEST(HistorySeries, DecimationKeepsEachBucketsLeastAndGreatestXAndY) {
  RunHistory h;
  std::vector<Sample> s = run(50000);
  s[12345].theta_deg = 95.0;  // a one-sample spike and a dip
  s[31337].theta_deg = -20.0;
  h.append(s);
  // θ against V: x is not monotone, so least and greatest x are picks of their own.
  HistorySeries series(&h, &Sample::voltage_V, &Sample::theta_deg);
  const std::size_t b = 1001, e = 48999, buckets = 700;
  series.set_range(b, e, {4000, buckets});
  std::size_t width = 1;
  while (width < (e - b + buckets - 1) / buckets) width *= 2;
  EXPECT_GE((e - b + width - 1) / width, buckets / 2);
  EXPECT_LE(series.size(), 4 * ((e - b) / width + 2));

  const std::vector<std::size_t> idx = drawn(series, s);
  EXPECT_TRUE(std::is_sorted(idx.begin(), idx.end()));
  EXPECT_TRUE(std::adjacent_find(idx.begin(), idx.end()) == idx.end());
  for (std::size_t k0 = b / width * width; k0 < e; k0 += width) {
    const std::size_t lo = std::max(k0, b), hi = std::min(k0 + width, e);
    auto by = [&](double Sample::*f) {
      return [f](const Sample& p, const Sample& q) { return p.*f < q.*f; };
    };
    const auto first = s.begin() + static_cast<std::ptrdiff_t>(lo);
    const auto last = s.begin() + static_cast<std::ptrdiff_t>(hi);
    std::vector<std::size_t> want;
    for (auto f : {&Sample::voltage_V, &Sample::theta_deg}) {
      want.push_back(static_cast<std::size_t>(std::min_element(first, last, by(f)) - s.begin()));
      want.push_back(static_cast<std::size_t>(std::max_element(first, last, by(f)) - s.begin()));
    }
    std::sort(want.begin(), want.end());
    want.erase(std::unique(want.begin(), want.end()), want.end());
    std::vector<std::size_t> got;
    for (std::size_t i : idx)
      if (i >= lo && i < hi) got.push_back(i);
    ASSERT_EQ(got, want) << "bucket [" << lo << ", " << hi << ")";
  }
  EXPECT_EQ(series.boundingRect().bottom(), 95.0);
  EXPECT_EQ(series.boundingRect().top(), -20.0);
}

// A bucket of NaN y (θ_d without a reference) is one NaN point, a gap in the curve; the
// bounding rect is of the finite points only.
TEST(HistorySeries, AllNaNBucketsAreGapsOutsideTheBounds) {
  RunHistory h;
  std::vector<Sample> s = run(40000);
  for (std::size_t i = 10000; i < 20000; ++i) s[i].theta_deg = kNaN;
  h.append(s);
  HistorySeries series(&h, &Sample::t_s, &Sample::theta_deg);
  series.set_range(0, s.size(), {4000, 500});
  std::size_t gaps = 0;
  for (std::size_t i = 0; i < series.size(); ++i) {
    const QPointF p = series.sample(i);
    if (std::isnan(p.y())) {
      ++gaps;
      EXPECT_GE(p.x(), s[10000].t_s - 1.0);
      EXPECT_LE(p.x(), s[19999].t_s);
    }
  }
  EXPECT_GT(gaps, 0u);
  const Extent e = extent_of(s, 0, s.size());
  EXPECT_EQ(series.boundingRect().top(), e.y0);
  EXPECT_EQ(series.boundingRect().bottom(), e.y1);
  EXPECT_EQ(series.boundingRect().left(), 0.0);
  EXPECT_EQ(series.boundingRect().right(), s.back().t_s);
}

// As the run grows and the window slides (the kept buckets reused), and when it jumps back
// (scrubbing), the points are those a fresh series draws, and hold the window's extremes.
TEST(HistorySeries, ASlidingWindowStaysTrueToItsSamples) {
  RunHistory h;
  const std::vector<Sample> s = run(90000, 0.0, 7);
  HistorySeries live(&h, &Sample::t_s, &Sample::theta_deg);
  const HistorySeries::Budget budget{4000, 600};
  const std::size_t window = 30000;
  std::size_t appended = 0;
  auto check = [&](std::size_t b, std::size_t e) {
    live.set_range(b, e, budget);
    HistorySeries fresh(&h, &Sample::t_s, &Sample::theta_deg);
    fresh.set_range(b, e, budget);
    ASSERT_EQ(live.size(), fresh.size()) << b << " … " << e;
    for (std::size_t i = 0; i < live.size(); ++i) ASSERT_EQ(live.sample(i), fresh.sample(i));
    const Extent x = extent_of(h.samples(), b, e);
    EXPECT_EQ(live.boundingRect().top(), x.y0);
    EXPECT_EQ(live.boundingRect().bottom(), x.y1);
  };
  while (appended < s.size()) {
    const std::size_t n = std::min<std::size_t>(777, s.size() - appended);
    h.append(std::span(s).subspan(appended, n));
    appended += n;
    check(appended > window ? appended - window : 0, appended);
  }
  check(5000, 5000 + window);  // scrubbed back
  check(appended - window, appended);
}

// Thinning moves the kept samples (a new generation): nothing drawn before is reused, and
// the older, thinned part still shows its extremes. A clear drops the old run's points.
TEST(HistorySeries, ThinnedAndClearedHistoriesAreReadAfresh) {
  RunHistory h(RunHistory::kMinCapacity);
  HistorySeries series(&h, &Sample::t_s, &Sample::theta_deg);
  std::vector<Sample> s = run(3 * RunHistory::kMinCapacity);
  s[200].theta_deg = 120.0;  // early: in what gets thinned
  h.append(std::span(s).first(RunHistory::kMinCapacity / 2));
  series.set_range(0, h.size(), {1000, 300});
  h.append(std::span(s).subspan(RunHistory::kMinCapacity / 2));
  ASSERT_TRUE(h.thinned());
  series.set_range(0, h.size(), {1000, 300});
  EXPECT_EQ(series.boundingRect().bottom(), 120.0);
  EXPECT_EQ(series.boundingRect().left(), 0.0);
  EXPECT_EQ(series.boundingRect().right(), s.back().t_s);
  for (std::size_t i = 1; i < series.size(); ++i) EXPECT_LT(series.t(i - 1), series.t(i));

  h.clear();
  series.set_range(0, h.size(), {1000, 300});
  EXPECT_EQ(series.size(), 0u);
  const std::vector<Sample> next = run(20000, 0.0, 99);
  h.append(std::vector<Sample>(next.begin(), next.begin() + 10000));
  series.set_range(0, h.size(), {1000, 300});
  const Extent e = extent_of(h.samples(), 0, h.size());
  EXPECT_EQ(series.boundingRect().top(), e.y0);
  EXPECT_EQ(series.boundingRect().bottom(), e.y1);
}

}  // namespace
}  // namespace smarm::ui
