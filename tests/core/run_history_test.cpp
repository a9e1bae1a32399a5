// The workbench's bounded history: however long the run, it stays under its capacity, keeps
// the latest samples exactly as made, and keeps every quantity's least and greatest value
// (docs/performance.md, "Memory").
#include "core/sim/run_history.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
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
template <class Samples>
std::vector<Range> ranges(const Samples& samples) {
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

// Every quantity of sample i from a fixed pseudo-random sequence: each thinned block keeps
// nearly its most samples, so the thinned part passes its share and is thinned again often.
Sample noisy(long i) {
  std::uint64_t x = 0x9E3779B97F4A7C15ULL * static_cast<std::uint64_t>(i + 1);
  auto next = [&x] {
    x ^= x >> 31;
    x *= 0xBF58476D1CE4E5B9ULL;
    x ^= x >> 29;
    return static_cast<double>(x >> 11) * 0x1p-53;
  };
  Sample s = smooth(i);
  for (std::size_t f = 1; f < kNumSampleFields; ++f) s.*kSampleFields[f].member = next();
  s.controller_state = {next(), next(), next(), kNaN};
  return s;
}

// Whether two samples are the same, every field and state (NaN the same as NaN).
bool same(const Sample& a, const Sample& b) {
  auto eq = [](double x, double y) { return x == y || (std::isnan(x) && std::isnan(y)); };
  for (const SampleField& f : kSampleFields) {
    if (!eq(a.*f.member, b.*f.member)) return false;
  }
  for (std::size_t k = 0; k < kMaxControllerStates; ++k) {
    if (!eq(a.controller_state[k], b.controller_state[k])) return false;
  }
  return a.controller_kind == b.controller_kind;
}

// Checks a history against every sample appended to it, by brute force.
void expect_true_to(const RunHistory& h, const std::vector<Sample>& all) {
  const SampleView kept = h.samples();
  ASSERT_LE(h.size(), h.capacity());
  ASSERT_EQ(kept.size(), h.size());
  // Memory: the capacity and a fifth, and two blocks, however long the run.
  ASSERT_LE(h.held_samples(), h.capacity() + h.capacity() / 5 + 2 * RunHistory::kBlock);
  // The whole part is the latest samples exactly; once thinning began, as many as the whole
  // part holds less a tenth of the capacity.
  const SampleView whole = h.whole_samples();
  ASSERT_LE(whole.size(), h.whole_capacity());
  if (h.thinned()) {
    ASSERT_GE(whole.size(), h.whole_capacity() - h.capacity() / 10);
  } else {
    ASSERT_EQ(whole.size(), all.size());
  }
  ASSERT_LE(h.size() - whole.size(), h.capacity() / 5);
  const std::size_t offset = all.size() - whole.size();
  for (std::size_t k = 0; k < whole.size(); ++k) {
    ASSERT_TRUE(same(whole[k], all[offset + k])) << "whole sample " << k;
    ASSERT_EQ(&whole[k], &kept[h.size() - whole.size() + k]);
  }
  // Every kept sample is one appended, as it was made (sample i has t = i / 100 s), in
  // strictly increasing time, the first one among them.
  for (std::size_t k = 0; k < kept.size(); ++k) {
    const auto i = static_cast<std::size_t>(std::lround(kept[k].t_s * 100.0));
    ASSERT_LT(i, all.size());
    ASSERT_TRUE(same(kept[k], all[i])) << "kept sample " << k;
    if (k > 0) {
      ASSERT_LT(kept[k - 1].t_s, kept[k].t_s) << "kept sample " << k;
    }
  }
  if (!all.empty()) {
    ASSERT_EQ(kept.front().t_s, all.front().t_s);
  }
  // Every quantity's least and greatest over the whole run.
  expect_same_ranges(ranges(all), ranges(kept));
  // lower_index as a scan finds it, at kept times and between them.
  for (std::size_t k = 0; k < kept.size(); k += 1 + kept.size() / 50) {
    for (const double t : {kept[k].t_s, kept[k].t_s + 0.005}) {
      std::size_t scan = 0;
      while (scan < kept.size() && kept[scan].t_s < t) ++scan;
      ASSERT_EQ(h.lower_index(t), scan) << "t = " << t;
    }
  }
}

TEST(RunHistory, ManyThinningPassesKeepEveryExtremeTheOrderAndTheLatestSamplesExactly) {
  // Twenty capacities of samples that keep the most a block can, in frames of every size from
  // one sample to several blocks: the whole part fills about two hundred times, and the
  // thinned part passes its share and is thinned again several times. Spikes early on must
  // survive all of it.
  RunHistory h(RunHistory::kMinCapacity);
  std::vector<Sample> all;
  std::uint64_t generation = h.generation();
  long generations = 0, thinned_again = 0;
  std::size_t thinned_part = 0;
  const long total = 20 * static_cast<long>(h.capacity());
  for (long i = 0, frame = 0; i < total; ++frame) {
    const SampleView before = h.samples();
    const std::vector<Sample> was(before.begin(), before.end());
    const long n = std::min<long>(total - i, frame % 7 == 0 ? 1 : 1 + (frame * 389) % 1900);
    std::vector<Sample> samples;
    for (long k = 0; k < n; ++k, ++i) {
      Sample s = noisy(i);
      // Out of the noise's [0, 1), each in a quantity of its own; some at the ends of
      // 512-sample stretches, where blocks of any power-of-two size begin and end.
      if (i == 3) s.voltage_V = 12.5;
      if (i == 511) s.theta_deg = -4.0;
      if (i == 512) s.omega_deg_s = 9.0;
      if (i == 1023) s.stress_MPa = 5.0;
      if (i == 2047) s.martensite = 2.0;
      if (i == 4095) s.command_V = -2.0;
      if (i == 5000) s.controller_state[2] = -7.0;
      if (i == 10239) s.energy_J = 3.0;
      if (i == 30001) s.temperature_C = -3.0;
      samples.push_back(s);
    }
    all.insert(all.end(), samples.begin(), samples.end());
    h.append(samples);
    SCOPED_TRACE("after " + std::to_string(all.size()) + " samples");
    expect_true_to(h, all);
    if (HasFatalFailure()) return;
    // The thinned part shrinks only when thinned again.
    if (h.size() - h.whole_samples().size() < thinned_part) ++thinned_again;
    thinned_part = h.size() - h.whole_samples().size();
    if (h.generation() == generation) {
      // An append that keeps the generation keeps every index: what a plot cached holds.
      ASSERT_GE(h.size(), was.size());
      for (std::size_t k = 0; k < was.size(); ++k) ASSERT_TRUE(same(h.samples()[k], was[k]));
    } else {
      generation = h.generation();
      ++generations;
    }
  }
  EXPECT_TRUE(h.thinned());
  EXPECT_GE(thinned_again, 3);
  // The indices change about once a tenth of the capacity, not at every frame.
  EXPECT_LE(generations, total / static_cast<long>(h.capacity() / 10 - RunHistory::kBlock) + 1);
  EXPECT_GE(generations, total / static_cast<long>(h.capacity()));
}

TEST(RunHistory, OneSampleAtATimeTheWholePartFillsExactlyThenThins) {
  RunHistory h(RunHistory::kMinCapacity);
  std::vector<Sample> all;
  for (long i = 0; i < 3 * static_cast<long>(h.capacity()); ++i) {
    all.push_back(noisy(i));
    h.append(std::span(&all.back(), 1));
    // Up to the whole part's capacity every sample is kept whole; one more starts thinning.
    ASSERT_EQ(h.thinned(), all.size() > h.whole_capacity()) << all.size();
    if (all.size() % 97 == 0 || all.size() == h.whole_capacity() + 1) {
      SCOPED_TRACE("after " + std::to_string(all.size()) + " samples");
      expect_true_to(h, all);
      if (HasFatalFailure()) return;
    }
  }
}

TEST(RunHistory, ACopyMidThinningGoesOnAsTheOriginalWould) {
  // Copied and moved at every stage of the thinning out of sight, a history goes on to keep
  // the same samples as one never copied.
  RunHistory h(RunHistory::kMinCapacity);
  std::vector<Sample> all;
  for (long i = 0; i < 8 * static_cast<long>(h.capacity()); i += 300) {
    std::vector<Sample> frame;
    for (long k = i; k < i + 300; ++k) frame.push_back(noisy(k));
    all.insert(all.end(), frame.begin(), frame.end());
    RunHistory copy(h);
    copy.append(frame);
    h.append(frame);
    ASSERT_EQ(copy.size(), h.size());
    for (std::size_t k = 0; k < h.size(); ++k) ASSERT_TRUE(same(copy.samples()[k], h.samples()[k]));
    RunHistory moved(std::move(copy));
    EXPECT_TRUE(copy.empty());
    h = std::move(moved);
  }
  expect_true_to(h, all);
}

}  // namespace
}  // namespace smarm
