#include "core/study/paper_verify.hpp"

#include <algorithm>
#include <atomic>
#include <optional>

#include <nlohmann/json.hpp>

#include "core/base/worker_threads.hpp"
#include "core/sim/simulator.hpp"
#include "core/study/paper.hpp"
#include "core/study/paper_captions.hpp"

namespace smarm {

nlohmann::json measure_paper(const Scenario& hysteresis, const Scenario& tracking) {
  const auto hys = Simulator(hysteresis).run_to_end();
  const auto trk = Simulator(tracking).run_to_end();
  return paper_summary(measure_hysteresis(hys, hysteresis), measure_tracking(trk, tracking),
                       measure_voltage(trk, tracking));
}

Verdict verify_paper(const Scenario& hysteresis, const Scenario& tracking,
                     const nlohmann::json& base, const VerifySettings& v, int threads) {
  const int n = std::clamp(v.perturbations, 0, kMaxPerturbations);
  std::vector<std::optional<std::vector<NamedFigure>>> measured(static_cast<std::size_t>(n));
  std::vector<std::string> errors(static_cast<std::size_t>(n));
  std::atomic<int> next{0};
  auto worker = [&] {
    for (int k = next.fetch_add(1); k < n; k = next.fetch_add(1)) {
      try {
        measured[k] = json_figures(measure_paper(perturbed_scenario(hysteresis, k, v.seed),
                                                 perturbed_scenario(tracking, k, v.seed)));
      } catch (const std::exception& e) {
        errors[k] = perturbation_text(tracking, k) + ": " + e.what();
      }
    }
  };
  run_on_threads(std::min(threads, n), worker);
  std::vector<std::vector<NamedFigure>> runs{json_figures(base)};
  std::vector<std::string> failures;
  for (int k = 0; k < n; ++k) {
    if (measured[k]) {
      runs.push_back(*measured[k]);
    } else {
      failures.push_back(errors[k]);
    }
  }
  Verdict verdict = spread_of(runs, v);
  verdict.failures = std::move(failures);
  return verdict;
}

}  // namespace smarm
