// The window's history (RunHistory) as the window fills it at 100×: frames of 167 samples
// (1.67 s at 100 Hz each 16 ms) from empty to past the capacity, through its thinning. The
// longest append is the pause the window would show (docs/performance.md, "Memory").
// Run: ./build/bench/smarm_bench --benchmark_filter=History  (Release build)
#include <benchmark/benchmark.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <vector>

#include "core/sim/run_history.hpp"

namespace {

// This thread's CPU time, ms: unlike the wall clock, not lengthened when the machine's other
// work takes the core away mid-append.
double thread_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}

// Appends `total` samples made by `make` (sample n) in frames of 167, timing each append.
void append_frames(benchmark::State& state, long total,
                   const std::function<void(smarm::Sample&, long)>& make) {
  double longest_ms = 0.0, longest_cpu_ms = 0.0, total_cpu_ms = 0.0;
  long frames = 0;
  for (auto _ : state) {
    smarm::RunHistory history;
    std::vector<smarm::Sample> frame(167);
    for (long n = 0; n < total;) {
      for (smarm::Sample& s : frame) make(s, n++);
      const auto t0 = std::chrono::steady_clock::now();
      const double cpu0 = thread_cpu_ms();
      history.append(frame);
      const double cpu = thread_cpu_ms() - cpu0;
      const std::chrono::duration<double, std::milli> took = std::chrono::steady_clock::now() - t0;
      longest_ms = std::max(longest_ms, took.count());
      longest_cpu_ms = std::max(longest_cpu_ms, cpu);
      total_cpu_ms += cpu;
      ++frames;
    }
    benchmark::DoNotOptimize(history.size());
  }
  state.counters["longest_append_ms"] = longest_ms;
  state.counters["longest_append_cpu_ms"] = longest_cpu_ms;
  state.counters["mean_append_cpu_us"] = 1000.0 * total_cpu_ms / static_cast<double>(frames);
  state.counters["frames"] = static_cast<double>(frames);
}

// 1.3 million samples, twice the capacity, only θ moving: the whole part fills and is thinned.
void BM_HistoryAppendAt100x(benchmark::State& state) {
  append_frames(state, 8000 * 167, [](smarm::Sample& s, long n) {
    s.t_s = 0.01 * static_cast<double>(n);
    s.theta_deg = std::sin(0.001 * static_cast<double>(n));
  });
}

// The worst case: every quantity changing at every sample (a fixed pseudo-random sequence), so
// each thinned block keeps its most samples; to five times the capacity, 3.6 million samples,
// so the thinned part passes its share and is thinned again.
void BM_HistoryAppendAt100xEveryQuantity(benchmark::State& state) {
  std::uint64_t noise = 12345;
  auto next = [&noise] {
    noise = noise * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(noise >> 11) * 0x1p-53;
  };
  append_frames(state, 5 * 720000, [&next](smarm::Sample& s, long n) {
    s.t_s = 0.01 * static_cast<double>(n);
    for (std::size_t f = 1; f < smarm::kNumSampleFields; ++f) {
      s.*smarm::kSampleFields[f].member = next();
    }
    for (double& x : s.controller_state) x = next();
  });
}

}  // namespace

BENCHMARK(BM_HistoryAppendAt100x)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_HistoryAppendAt100xEveryQuantity)->Unit(benchmark::kMillisecond)->Iterations(1);
