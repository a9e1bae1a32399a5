// Speed of whole runs and of the interactive stepping the workbench does.
// Run: ./build/bench/smarm_bench  (Release build)
#include <benchmark/benchmark.h>

#include <vector>

#include "core/presets.hpp"
#include "core/simulator.hpp"

namespace {

void run_preset(benchmark::State& state, const char* name) {
  const smarm::Scenario s = smarm::load_preset(name);
  long steps = 0;
  for (auto _ : state) {
    smarm::Simulator sim(s);
    auto samples = sim.run_to_end();
    benchmark::DoNotOptimize(samples.data());
    steps = sim.stats().steps;
  }
  state.counters["solver_steps"] = static_cast<double>(steps);
  state.counters["sim_s_per_wall_s"] =
      benchmark::Counter(s.duration_s * state.iterations(), benchmark::Counter::kIsRate);
}

void BM_PaperTracking(benchmark::State& state) { run_preset(state, "paper-tracking"); }
void BM_PaperHysteresis(benchmark::State& state) { run_preset(state, "paper-hysteresis"); }
void BM_Step(benchmark::State& state) { run_preset(state, "step"); }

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

BENCHMARK(BM_PaperTracking)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PaperHysteresis)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Step)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_InteractiveFrame100x)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
