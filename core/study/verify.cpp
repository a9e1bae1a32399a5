#include "core/study/verify.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <mutex>

#include <nlohmann/json.hpp>

#include "core/base/text.hpp"
#include "core/base/worker_threads.hpp"
#include "core/control/controller_registry.hpp"
#include "core/sim/simulator.hpp"
#include "core/solve/ode_system.hpp"
#include "core/study/run_summary.hpp"
#include "core/study/sweep_plan.hpp"

namespace smarm {
namespace {

// The jitter factor of one key in perturbation k: a function of (seed, k, key) alone, so a
// parameter draws the same factor whatever else the scenario holds.
double jitter(std::uint64_t seed, int k, std::string_view key) {
  static const SampleAxis unit{.key = "", .law = SampleAxis::Law::uniform, .a = -1.0, .b = 1.0};
  return 1.0 + kVerifyJitter * draw(unit, seed, static_cast<std::size_t>(k), draw_stream(key));
}

void jitter_gains(ControllerSettings& c, std::uint64_t seed, int k, const std::string& prefix) {
  const ControllerKind* kind = find_controller_kind(c.type);
  if (!kind) return;  // validation names it when the run is made
  for (const ControllerParam& p : kind->params) {
    if (p.kind != ParamKind::number) continue;  // a flag or a choice is not a measured number
    auto it = c.params.find(p.key);
    if (it == c.params.end()) continue;
    // Kept within the parameter's range: a gain at its bound stays at it.
    it->second =
        std::clamp(it->second * jitter(seed, k, prefix + std::string(p.key)), p.min, p.max);
  }
}

double step_rule_of(const Scenario& base) {
  return base.solver.step_growth == kOtherStepGrowth ? SolverSettings{}.step_growth
                                                     : kOtherStepGrowth;
}

std::string unit_of(const std::string& name) {
  static const std::pair<std::string_view, std::string_view> suffixes[] = {
      {"_deg", "deg"}, {"_C", "°C"}, {"_V", "V"}, {"_s", "s"}, {"_J", "J"}, {"_MPa", "MPa"}};
  for (const auto& [suffix, unit] : suffixes) {
    if (name.size() > suffix.size() && name.ends_with(suffix)) return std::string(unit);
  }
  return "";
}

void collect(const nlohmann::json& j, const std::string& path, std::vector<NamedFigure>& out) {
  if (j.is_object()) {
    for (const auto& [key, value] : j.items()) {
      collect(value, path.empty() ? key : path + "." + key, out);
    }
  } else if (j.is_number()) {
    out.push_back({path, unit_of(path), j.get<double>()});
  } else if (j.is_null()) {
    out.push_back({path, unit_of(path), std::numeric_limits<double>::quiet_NaN()});
  }
}

}  // namespace

Scenario perturbed_scenario(const Scenario& base, int k, std::uint64_t seed) {
  Scenario s = base;
  if (k == 0) {
    s.solver.rtol /= kTighterTolerances;
    s.solver.atol /= kTighterTolerances;
  } else if (k == 1) {
    s.solver.step_growth = step_rule_of(base);
  } else {
    for (const PlantParameterInfo& p : plant_parameter_table()) {
      s.plant.*p.member *= jitter(seed, k, "plant." + std::string(p.key));
    }
    jitter_gains(s.controller, seed, k, "controller.");
    for (std::size_t i = 0; i < s.compare.size(); ++i) {
      jitter_gains(s.compare[i], seed, k, "compare." + std::to_string(i) + ".");
    }
  }
  return s;
}

std::string perturbation_text(const Scenario& base, int k) {
  const Scenario s = perturbed_scenario(base, k, 0);
  if (k == 0) return "rtol " + num(s.solver.rtol) + ", atol " + num(s.solver.atol);
  if (k == 1) return "step_growth " + num(s.solver.step_growth);
  return "jitter " + num(kVerifyJitter) + " #" + std::to_string(k - 1);
}

double FigureSpread::spread() const {
  if (undefined_somewhere) return std::numeric_limits<double>::infinity();
  return high - low;  // NaN when undefined everywhere
}

bool FigureSpread::sensitive() const {
  const double s = spread();
  if (std::isnan(s)) return false;  // nothing to judge: undefined in every run alike
  return !(s < std::max(kRelativeSpread * std::abs(value), kAbsoluteSpread));
}

std::vector<std::string> Verdict::sensitive() const {
  std::vector<std::string> out;
  for (const FigureSpread& f : figures) {
    if (f.sensitive()) out.push_back(f.name);
  }
  return out;
}

const FigureSpread* Verdict::find(std::string_view name) const {
  for (const FigureSpread& f : figures) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

std::vector<NamedFigure> metric_figures(const RunMetrics& m) {
  std::vector<NamedFigure> out;
  for (const MetricInfo& info : kMetrics) {
    if (info.verified)
      out.push_back({std::string(info.name), std::string(info.unit), m.*info.member});
  }
  return out;
}

std::vector<NamedFigure> json_figures(const nlohmann::json& j) {
  std::vector<NamedFigure> out;
  collect(j, "", out);
  return out;
}

Verdict spread_of(const std::vector<std::vector<NamedFigure>>& runs, const VerifySettings& v) {
  Verdict verdict;
  verdict.perturbations = v.perturbations;
  verdict.seed = v.seed;
  if (runs.empty()) return verdict;
  for (const NamedFigure& b : runs[0]) {
    FigureSpread f{.name = b.name, .unit = b.unit, .value = b.value};
    bool any_defined = false;
    bool any_undefined = false;
    double low = std::numeric_limits<double>::infinity();
    double high = -low;
    for (const auto& run : runs) {
      const auto it = std::find_if(run.begin(), run.end(),
                                   [&](const NamedFigure& x) { return x.name == b.name; });
      const double x = it == run.end() ? std::numeric_limits<double>::quiet_NaN() : it->value;
      if (std::isfinite(x)) {
        any_defined = true;
        low = std::min(low, x);
        high = std::max(high, x);
      } else {
        any_undefined = true;
      }
    }
    if (any_defined) {
      f.low = low;
      f.high = high;
      f.undefined_somewhere = any_undefined;
    } else {
      f.low = f.high = std::numeric_limits<double>::quiet_NaN();
    }
    verdict.figures.push_back(f);
  }
  return verdict;
}

std::vector<PerturbedRun> run_perturbations(const Scenario& base, double metrics_from_s,
                                            const VerifySettings& v, int threads,
                                            const std::atomic<bool>* stop,
                                            std::atomic<int>* finished) {
  const int n = std::clamp(v.perturbations, 0, kMaxPerturbations);
  std::vector<PerturbedRun> out(static_cast<std::size_t>(n));
  std::atomic<int> next{0};
  std::atomic<bool> interrupted{false};
  auto worker = [&] {
    for (int k = next.fetch_add(1); k < n; k = next.fetch_add(1)) {
      PerturbedRun& r = out[static_cast<std::size_t>(k)];
      try {
        Simulator sim(perturbed_scenario(base, k, v.seed));
        sim.set_stop_flag(stop);
        MetricsAccumulator metrics(metrics_from_s);
        sim.stream_to_end([&metrics](const Sample& s) { metrics.add(s); });
        r.metrics = metrics.result();
        set_solver_figures(*r.metrics, sim.stats());
      } catch (const Interrupted&) {
        interrupted = true;
        return;
      } catch (const SolverError& e) {
        r.error = perturbation_text(base, k) + ": solver failed at t = " + num(e.t_s()) +
                  " s: " + e.what();
      } catch (const std::exception& e) {
        r.error = perturbation_text(base, k) + ": " + e.what();
      }
      if (finished) ++*finished;
    }
  };
  run_on_threads(std::min(threads, n), worker);
  if (interrupted) throw Interrupted(0.0);
  return out;
}

Verdict verdict_of(const RunMetrics& base_metrics, const std::vector<PerturbedRun>& runs,
                   const Scenario& base, const VerifySettings& v) {
  std::vector<std::vector<NamedFigure>> figures{metric_figures(base_metrics)};
  std::vector<std::string> failures;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    if (runs[k].metrics) {
      figures.push_back(metric_figures(*runs[k].metrics));
    } else {
      failures.push_back(runs[k].error.empty()
                             ? perturbation_text(base, static_cast<int>(k)) + ": no result"
                             : runs[k].error);
    }
  }
  Verdict verdict = spread_of(figures, v);
  verdict.failures = std::move(failures);
  return verdict;
}

Verdict verify_run(const Scenario& base, const RunMetrics& base_metrics, double metrics_from_s,
                   const VerifySettings& v, int threads, const std::atomic<bool>* stop) {
  return verdict_of(base_metrics, run_perturbations(base, metrics_from_s, v, threads, stop), base,
                    v);
}

std::string verdict_text(const Verdict& v) {
  const std::string how = std::to_string(v.perturbations) + " perturbation" +
                          (v.perturbations == 1 ? "" : "s") + ", seed " + std::to_string(v.seed);
  if (v.robust()) return "robust (" + how + ")";
  std::string out = "sensitive:";
  const auto names = v.sensitive();
  for (std::size_t i = 0; i < names.size(); ++i) out += (i ? ", " : " ") + names[i];
  for (std::size_t i = 0; i < v.failures.size(); ++i) {
    out += (i || !names.empty() ? "; " : " ") + v.failures[i];
  }
  return out + " (" + how + ")";
}

std::string value_with_spread(const FigureSpread& f) {
  const double s = f.spread();
  if (std::isnan(f.value)) return "nan";
  if (std::isinf(s)) return num(f.value) + " ± undefined";
  if (!(s > 0.0)) return num(f.value) + " ± 0";
  // The spread to one significant digit, rounded up, and the value to the same place.
  const int decimals = std::clamp(static_cast<int>(-std::floor(std::log10(s))), 0, 12);
  const double scale = std::pow(10.0, decimals);
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.*f ± %.*f", decimals, f.value, decimals,
                std::ceil(s * scale) / scale);
  return buf;
}

nlohmann::json verdict_json(const Verdict& v) {
  nlohmann::json spreads = nlohmann::json::object();
  for (const FigureSpread& f : v.figures) {
    const double s = f.spread();
    spreads[f.name] = std::isfinite(s) ? nlohmann::json(s) : nlohmann::json(nullptr);
  }
  return {{"perturbations", v.perturbations}, {"seed", v.seed},         {"robust", v.robust()},
          {"sensitive", v.sensitive()},       {"failures", v.failures}, {"spreads", spreads}};
}

}  // namespace smarm
