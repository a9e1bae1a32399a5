// Speed of the fit (issue 26): six parameters of the paper's hysteresis run, 20 % off Table 1,
// fitted to a 480 s log at 100 Hz (48 001 samples of θ with 0.2° and T with 1 K of noise) on
// two threads. Target: at most 60 s on the project's 2-core machine.
// Run: ./build/bench/smarm_fit_bench  (Release build)
#include <benchmark/benchmark.h>

#include "core/fit/fit_solver.hpp"
#include "tests/core/fit_logs.hpp"

namespace {

void six_parameter_fit(benchmark::State& state) {
  smarm::fit_testing::LogRecipe recipe;
  recipe.truth = smarm::fit_testing::changed_truth(100.0);
  const smarm::CsvLog log = smarm::fit_testing::make_log(recipe);
  const smarm::Scenario base = smarm::load_preset("paper-hysteresis");
  std::vector<smarm::FitParameter> params;
  for (const char* p : {"plant.h0_W_per_m2K=10:40", "plant.A_s_C=80:120", "plant.A_f_C=85:130",
                        "plant.M_s_C=45:85", "plant.M_f_C=35:75", "plant.eps_L=0.01:0.04"}) {
    params.push_back(smarm::parse_fit_parameter(p, base));
  }
  const smarm::FitProblem problem(base, smarm::fit_data(log, {}, "bench"), params);
  smarm::FitSettings settings;
  settings.jobs = 2;
  smarm::FitResult r;
  for (auto _ : state) {
    r = smarm::fit(problem, settings);
    benchmark::DoNotOptimize(r.cost);
  }
  state.counters["runs"] = static_cast<double>(r.simulations);
  state.counters["iterations"] = r.iterations;
  state.counters["samples"] = static_cast<double>(log.samples.size());
}
BENCHMARK(six_parameter_fit)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
