// Speed of whole runs and of the interactive stepping the workbench does.
// Run: ./build/bench/smarm_bench  (Release build)
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "core/metrics.hpp"
#include "core/presets.hpp"
#include "core/run_history.hpp"
#include "core/simulator.hpp"

namespace {

void run_preset(benchmark::State& state, const char* name) {
  const smarm::Scenario s = smarm::load_preset(name);
  smarm::SolverStats work;
  for (auto _ : state) {
    smarm::Simulator sim(s);
    auto samples = sim.run_to_end();
    benchmark::DoNotOptimize(samples.data());
    work = sim.stats();
  }
  // The solver's work per run (docs/performance.md): what a faster run must do less of.
  state.counters["steps"] = static_cast<double>(work.steps);
  state.counters["rhs"] = static_cast<double>(work.rhs_evals + work.jacobian_rhs_evals);
  state.counters["jacobians"] = static_cast<double>(work.jacobian_evals);
  state.counters["newton"] = static_cast<double>(work.newton_iters);
  state.counters["restarts"] = static_cast<double>(work.restarts);
  state.counters["sim_s_per_wall_s"] =
      benchmark::Counter(s.duration_s * state.iterations(), benchmark::Counter::kIsRate);
}

void BM_PaperTracking(benchmark::State& state) { run_preset(state, "paper-tracking"); }
void BM_PaperHysteresis(benchmark::State& state) { run_preset(state, "paper-hysteresis"); }
void BM_Step(benchmark::State& state) { run_preset(state, "step"); }

// The same run streamed through the metrics, as `smarm run` and a sweep make it.
void BM_PaperTrackingStreamed(benchmark::State& state) {
  const smarm::Scenario s = smarm::load_preset("paper-tracking");
  for (auto _ : state) {
    smarm::Simulator sim(s);
    smarm::MetricsAccumulator metrics(120.0);
    sim.stream_to_end([&metrics](const smarm::Sample& x) { metrics.add(x); });
    benchmark::DoNotOptimize(metrics.result().rms_error_deg);
  }
}

// The workbench at 100× speed and 60 frames per second: advance 100/60 s per frame.
void BM_InteractiveFrame100x(benchmark::State& state) {
  const smarm::Scenario s = smarm::load_preset("paper-tracking");
  smarm::Simulator sim(s);
  std::vector<smarm::Sample> out;
  double t = 0.0;
  for (auto _ : state) {
    t += 100.0 / 60.0;
    if (t > s.duration_s) {
      sim.reset();
      t = 100.0 / 60.0;
    }
    out.clear();
    sim.advance_to(t, out);
    benchmark::DoNotOptimize(out.data());
  }
}

}  // namespace

// The window's history at 100× (a frame of 167 samples, 1.67 s at 100 Hz) from empty to
// full and on, through its thinning: the mean time an append takes, and the longest (a pause
// the window would show; docs/performance.md, "Memory").
void BM_HistoryAppendAt100x(benchmark::State& state) {
  double longest_ms = 0.0;
  long frames = 0;
  for (auto _ : state) {
    smarm::RunHistory history;
    std::vector<smarm::Sample> frame(167);
    long n = 0;
    for (int f = 0; f < 8000; ++f) {  // 1.3 million samples, twice the capacity
      for (smarm::Sample& s : frame) {
        s.t_s = 0.01 * static_cast<double>(n);
        s.theta_deg = std::sin(0.001 * static_cast<double>(n++));
      }
      const auto t0 = std::chrono::steady_clock::now();
      history.append(frame);
      const std::chrono::duration<double, std::milli> took = std::chrono::steady_clock::now() - t0;
      longest_ms = std::max(longest_ms, took.count());
      ++frames;
    }
    benchmark::DoNotOptimize(history.size());
  }
  state.counters["longest_append_ms"] = longest_ms;
  state.counters["frames"] = static_cast<double>(frames);
}

BENCHMARK(BM_PaperTracking)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PaperHysteresis)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Step)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PaperTrackingStreamed)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_InteractiveFrame100x)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_HistoryAppendAt100x)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
