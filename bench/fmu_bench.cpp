// The FMU's state functions (docs/fmu.md, "State"): fmi2GetFMUstate copies the journal,
// fmi2SetFMUstate runs the simulator again from t = 0 through it, so its cost grows with the
// simulated time of the state; the serialized state grows with the live changes made.
// Measured on core/fmu's FmuModel, which the C functions call directly.
#include <benchmark/benchmark.h>

#include "core/fmu/fmu_model.hpp"
#include "core/scenario/presets.hpp"

namespace smarm {
namespace {

// An instance of the paper's tracking run at t_s, in 10 ms steps, with `changes` gain
// changes along the way.
std::unique_ptr<FmuModel> instance_at(double t_s, int changes) {
  auto m = std::make_unique<FmuModel>(load_preset("paper-tracking"), false, std::filesystem::path{},
                                      FmuModel::Logger{});
  m->enter_initialization();
  m->exit_initialization();
  const unsigned K = 2000;
  const int steps = static_cast<int>(t_s * 100 + 0.5);
  for (int k = 0; k < steps; ++k) {
    if (changes > 0 && k % (steps / changes) == 0) {
      const double gain = 8.0 + (k / (steps / changes)) % 2;
      m->set(FmuType::real, {&K, 1}, {&gain, 1});
    }
    m->do_step(k * 0.01, 0.01);
  }
  return m;
}

void BM_FmuSetState(benchmark::State& state) {
  const double t = static_cast<double>(state.range(0));
  auto m = instance_at(t, static_cast<int>(state.range(1)));
  FmuSnapshot s;
  m->get_state(s);
  for (auto _ : state) {
    if (m->set_state(s) != FmuStatus::ok) state.SkipWithError("set_state failed");
  }
  state.counters["state_bytes"] = static_cast<double>(serialize(s).size());
}
BENCHMARK(BM_FmuSetState)
    ->Args({10, 0})
    ->Args({60, 0})
    ->Args({240, 0})
    ->Args({240, 1000})
    ->Unit(benchmark::kMillisecond);

void BM_FmuGetState(benchmark::State& state) {
  auto m = instance_at(60, static_cast<int>(state.range(0)));
  for (auto _ : state) {
    FmuSnapshot s;
    m->get_state(s);
    benchmark::DoNotOptimize(s);
  }
}
BENCHMARK(BM_FmuGetState)->Arg(0)->Arg(1000)->Unit(benchmark::kMicrosecond);

// A 10 ms doStep with the output read, the cost an importer pays per communication step.
void BM_FmuDoStep(benchmark::State& state) {
  auto m = instance_at(0, 0);
  double t = 0;
  const unsigned theta = 1;
  double v = 0;
  for (auto _ : state) {
    m->do_step(t, 0.01);
    m->get(FmuType::real, {&theta, 1}, {&v, 1});
    t += 0.01;
  }
}
BENCHMARK(BM_FmuDoStep)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace smarm

BENCHMARK_MAIN();
