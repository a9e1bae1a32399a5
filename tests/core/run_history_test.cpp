// The workbench's bounded history: however long the run, it stays under its capacity, keeps
// the latest samples exactly as made, and keeps every quantity's least and greatest value
// (docs/performance.md, "Memory").
#include "core/sim/run_history.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace smarm {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A smooth run at 100 Hz: slow sines of different periods in every quantity, a reference
// that is NaN (no reference), and a controller with two states (the others NaN).
Sample smooth(long i) {
  const double t = static_cast<double>(i) / 100.0;
  Sample s;
  s.t_s = t;
  double phase = 0.0;
  for (std::size_t f = 1; f < kNumSampleFields; ++f) {
    phase += 0.7;
    s.*kSampleFields[f].member = std::sin(2.0 * std::numbers::pi * t / (40.0 + 13.0 * f) + phase);
  }
  s.theta_ref_deg = kNaN;
  s.error_deg = kNaN;
  s.controller_kind = 0;
  s.controller_state = {std::cos(t / 50.0), 0.001 * t, kNaN, kNaN};
  return s;
}

double channel_of(const Sample& s, std::size_t c) {
  return c + 1 < kNumSampleFields ? s.*kSampleFields[c + 1].member
                                  : s.controller_state[c + 1 - kNumSampleFields];
}

// Least and greatest of each channel over samples, NaN ignored (NaN when there are none).
struct Range {
  double lo = kNaN, hi = kNaN;
};
std::vector<Range> ranges(std::span<const Sample> samples) {
  std::vector<Range> r(kExtremeChannels);
  for (const Sample& s : samples) {
    for (std::size_t c = 0; c < kExtremeChannels; ++c) {
      const double v = channel_of(s, c);
      if (std::isnan(v)) continue;
      if (std::isnan(r[c].lo) || v < r[c].lo) r[c].lo = v;
      if (std::isnan(r[c].hi) || v > r[c].hi) r[c].hi = v;
    }
  }
  return r;
}

void expect_same_ranges(const std::vector<Range>& a, const std::vector<Range>& b) {
  for (std::size_t c = 0; c < kExtremeChannels; ++c) {
    SCOPED_TRACE("channel " + std::to_string(c));
    if (std::isnan(a[c].lo)) {
      EXPECT_TRUE(std::isnan(b[c].lo));
      continue;
    }
    EXPECT_EQ(a[c].lo, b[c].lo);
    EXPECT_EQ(a[c].hi, b[c].hi);
  }
}

TEST(KeepBlockExtremes, AMonotoneRampKeepsOnlyTheEndsOfEachBlock) {
  // Every quantity rises with t, so each block's least and greatest are its first and last.
  std::vector<Sample> ramp;
  for (long i = 0; i < 1000; ++i) {
    Sample s;
    s.t_s = 0.01 * static_cast<double>(i);
    for (std::size_t f = 1; f < kNumSampleFields; ++f) s.*kSampleFields[f].member = s.t_s * f;
    s.controller_state = {s.t_s, kNaN, kNaN, kNaN};
    ramp.push_back(s);
  }
  const std::vector<Sample> kept = keep_block_extremes(ramp, 100);
  ASSERT_EQ(kept.size(), 20u);  // ten blocks, two samples each
  for (std::size_t b = 0; b < 10; ++b) {
    EXPECT_EQ(kept[2 * b].t_s, ramp[100 * b].t_s);
    EXPECT_EQ(kept[2 * b + 1].t_s, ramp[100 * b + 99].t_s);
  }
}

TEST(KeepBlockExtremes, EachBlockKeepsTheLeastAndGreatestOfEveryQuantity) {
  std::vector<Sample> run;
  for (long i = 0; i < 5000; ++i) run.push_back(smooth(i));
  run[1234].temperature_C = 99.0;  // a one-sample spike in one quantity
  run[3333].controller_state[1] = -5.0;
  const std::size_t block = 256;
  const std::vector<Sample> kept = keep_block_extremes(run, block);
  EXPECT_LE(kept.size(), (run.size() / block + 1) * kMaxKeptPerBlock);
  EXPECT_TRUE(std::is_sorted(kept.begin(), kept.end(),
                             [](const Sample& a, const Sample& b) { return a.t_s <= b.t_s; }));
  for (std::size_t begin = 0; begin < run.size(); begin += block) {
    const std::size_t end = std::min(run.size(), begin + block);
    const double t0 = run[begin].t_s, t1 = run[end - 1].t_s;
    std::vector<Sample> in_block;
    std::copy_if(kept.begin(), kept.end(), std::back_inserter(in_block),
                 [&](const Sample& s) { return s.t_s >= t0 && s.t_s <= t1; });
    SCOPED_TRACE("block from " + std::to_string(begin));
    EXPECT_EQ(in_block.front().t_s, t0);
    EXPECT_EQ(in_block.back().t_s, t1);
    expect_same_ranges(ranges(std::span(run).subspan(begin, end - begin)), ranges(in_block));
  }
}

TEST(RunHistory, StaysBoundedAndKeepsTheLatestSamplesWholeAndEveryExtreme) {
  RunHistory h(RunHistory::kMinCapacity);
  std::vector<Sample> all;
  // Ten times the capacity, in frames of various sizes, with spikes early on that must
  // survive being thinned again and again.
  long i = 0;
  const long total = 10 * static_cast<long>(h.capacity());
  while (i < total) {
    std::vector<Sample> frame;
    for (long k = 0; k < 1 + i % 997 && i < total; ++k, ++i) {
      Sample s = smooth(i);
      if (i == 77) s.voltage_V = 12.5;
      if (i == 20000) s.martensite = -0.5;
      frame.push_back(s);
    }
    all.insert(all.end(), frame.begin(), frame.end());
    h.append(frame);
    ASSERT_LE(h.size(), h.capacity());
  }
  EXPECT_TRUE(h.thinned());
  EXPECT_TRUE(std::is_sorted(h.samples().begin(), h.samples().end(),
                             [](const Sample& a, const Sample& b) { return a.t_s <= b.t_s; }));
  // The latest samples are the run's own, as many as the whole part holds.
  const auto whole = h.whole_samples();
  EXPECT_GE(whole.size(), h.whole_capacity() - h.capacity() / 10);
  const std::size_t offset = all.size() - whole.size();
  for (std::size_t k = 0; k < whole.size(); ++k) {
    ASSERT_EQ(whole[k].t_s, all[offset + k].t_s);
    ASSERT_EQ(whole[k].temperature_C, all[offset + k].temperature_C);
  }
  // The whole run's extremes, the early spikes among them, are all kept.
  expect_same_ranges(ranges(all), ranges(h.samples()));
  EXPECT_EQ(h.samples().front().t_s, 0.0);
  EXPECT_EQ(h.lower_index(h.whole_samples().front().t_s), h.size() - whole.size());
}

TEST(RunHistory, AShortRunIsKeptWholeAndClearStartsAgain) {
  RunHistory h;
  std::vector<Sample> run;
  for (long i = 0; i < 30000; ++i) run.push_back(smooth(i));
  h.append(run);
  EXPECT_FALSE(h.thinned());
  EXPECT_EQ(h.size(), run.size());
  EXPECT_EQ(h.whole_samples().size(), run.size());
  h.clear();
  EXPECT_TRUE(h.empty());
  EXPECT_FALSE(h.thinned());
}

TEST(RunHistory, AppendingItsOwnSamplesCopiesThemFirst) {
  // The vector may move as it grows (here past the size where it reserves its capacity).
  RunHistory h;
  std::vector<Sample> run;
  for (long i = 0; i < 5000; ++i) run.push_back(smooth(i));
  h.append(run);
  h.append(h.whole_samples());
  ASSERT_EQ(h.size(), 10000u);
  for (std::size_t i = 0; i < run.size(); ++i) {
    ASSERT_EQ(h.samples()[5000 + i].t_s, run[i].t_s);
    ASSERT_EQ(h.samples()[5000 + i].theta_deg, run[i].theta_deg);
  }
}

TEST(RunHistory, ACopyOrAClearHasANewGenerationAnAppendKeepsIt) {
  RunHistory h;
  h.append(std::vector<Sample>{smooth(0)});
  const auto g = h.generation();
  h.append(std::vector<Sample>{smooth(1)});
  EXPECT_EQ(h.generation(), g);
  RunHistory copy(h);
  EXPECT_NE(copy.generation(), g);
  RunHistory assigned;
  assigned = h;
  EXPECT_NE(assigned.generation(), g);
  EXPECT_NE(assigned.generation(), copy.generation());
  EXPECT_EQ(assigned.size(), 2u);
  h.clear();
  EXPECT_NE(h.generation(), g);
}

TEST(RunHistory, OneHugeAppendIsThinnedAtOnce) {
  // A replayed log longer than the capacity arrives in one piece.
  RunHistory h(RunHistory::kMinCapacity);
  std::vector<Sample> run;
  for (long i = 0; i < 20 * static_cast<long>(h.capacity()); ++i) run.push_back(smooth(i));
  h.append(run);
  EXPECT_LE(h.size(), h.capacity());
  EXPECT_EQ(h.latest().t_s, run.back().t_s);
  expect_same_ranges(ranges(run), ranges(h.samples()));
}

}  // namespace
}  // namespace smarm
