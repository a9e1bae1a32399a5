// Speed of whole runs and of the interactive stepping the workbench does.
// Run: ./build/bench/smarm_bench  (Release build)
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <span>
#include <vector>

#include "core/scenario/presets.hpp"
#include "core/sim/metrics.hpp"
#include "core/sim/simulator.hpp"
#include "core/solve/cvode_integrator.hpp"
#include "core/study/verify.hpp"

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

// The same run with --verify's four perturbations, all on this thread: its CPU time over
// BM_PaperTrackingStreamed's is what --verify costs (issue 24 allows 5×).
void BM_PaperTrackingVerified(benchmark::State& state) {
  const smarm::Scenario s = smarm::load_preset("paper-tracking");
  for (auto _ : state) {
    smarm::Simulator sim(s);
    smarm::MetricsAccumulator metrics(120.0);
    sim.stream_to_end([&metrics](const smarm::Sample& x) { metrics.add(x); });
    const smarm::Verdict v = smarm::verify_run(s, metrics.result(), 120.0, {}, 1);
    benchmark::DoNotOptimize(v.figures.data());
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

// What CVODE's own work costs a step, with a right-hand side of next to nothing: eight
// decoupled linear states, y_i' = -l_i y_i + sin(w_i t), decay rates from 0.1 to 1000 /s (as
// the arm's and the wire's) and forcings of 0.05 to 0.4 Hz (as the reference), with the
// paper run's solver settings for 240 s and no switching functions. The time a step is the
// floor under any run of the model with CVODE at these settings (docs/performance.md).
class ForcedDecays final : public smarm::OdeSystem {
 public:
  ForcedDecays() {
    for (std::size_t i = 0; i < 8; ++i) {
      rate_[i] = 0.1 * std::pow(10.0, 4.0 * static_cast<double>(i) / 7.0);
      w_[i] = 2.0 * 3.141592653589793 * (0.05 + 0.05 * static_cast<double>(i));
    }
  }
  int size() const override { return 8; }
  int num_roots() const override { return 0; }
  void rhs(double t, std::span<const double> y, std::span<double> ydot) override {
    for (std::size_t i = 0; i < 8; ++i) ydot[i] = -rate_[i] * y[i] + std::sin(w_[i] * t);
  }
  void roots(double, std::span<const double>, std::span<double>) override {}

 private:
  double rate_[8];
  double w_[8];
};

void BM_CvodeFloor(benchmark::State& state) {
  const smarm::IntegratorSettings settings = smarm::integrator_settings(smarm::SolverSettings{});
  ForcedDecays system;
  long steps = 0;
  for (auto _ : state) {
    smarm::CvodeIntegrator cvode(system, settings);
    const std::vector<double> y0(8, 0.0);
    cvode.reinit(0.0, y0);
    while (cvode.step(240.0, 240.0) != smarm::CvodeIntegrator::Result::stop_time) {
    }
    steps = cvode.steps();
  }
  state.counters["steps"] = static_cast<double>(steps);
  state.counters["time_per_step"] = benchmark::Counter(
      static_cast<double>(steps) * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert, benchmark::Counter::kIs1000);
}

}  // namespace

BENCHMARK(BM_PaperTracking)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PaperHysteresis)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Step)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PaperTrackingStreamed)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PaperTrackingVerified)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_InteractiveFrame100x)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CvodeFloor)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
