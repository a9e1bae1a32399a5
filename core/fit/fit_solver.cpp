#include "core/fit/fit_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <numeric>
#include <optional>
#include <random>

#include <ceres/ceres.h>
#include <glog/logging.h>

#include "core/base/text.hpp"
#include "core/base/worker_threads.hpp"
#include "core/fit/fit_intervals.hpp"
#include "core/sim/simulator.hpp"

namespace smarm {
namespace {

using Outputs = std::vector<std::vector<double>>;
using Point = std::vector<double>;  // scaled parameters: 0 at a range's low end, 1 at its high

// The finite-difference step on the scaled parameters (0.1 % of a range): far above the
// solver's noise (rtol 1e-9) and small against the ranges' curvature.
constexpr double kStep = 1e-3;

// Runs the plant for points of the scaled parameters, several at once on threads.
class Runs {
 public:
  Runs(const FitProblem& problem, const FitSettings& settings)
      : problem_(problem), settings_(settings) {}

  std::vector<double> physical(const Point& u) const {
    std::vector<double> x(u.size());
    const auto& p = problem_.parameters();
    for (std::size_t j = 0; j < u.size(); ++j) x[j] = p[j].lo + u[j] * (p[j].hi - p[j].lo);
    return x;
  }

  /// Each point's outputs (nothing where the plant is invalid or the solver fails).
  std::vector<std::optional<Outputs>> run(const std::vector<Point>& points) {
    std::vector<std::optional<Outputs>> out(points.size());
    std::atomic<std::size_t> next{0};
    std::exception_ptr failure;
    std::mutex failure_mutex;
    const int threads = std::clamp(settings_.jobs, 1, static_cast<int>(points.size()));
    run_on_threads(threads, [&] {
      for (std::size_t i; (i = next++) < points.size();) {
        try {
          out[i] = problem_.simulate(physical(points[i]), settings_.stop);
        } catch (...) {  // Interrupted: rethrown on this thread, not across the pool
          const std::lock_guard lock(failure_mutex);
          failure = std::current_exception();
        }
      }
    });
    simulations_ += static_cast<long>(points.size());
    if (failure) std::rethrow_exception(failure);
    return out;
  }

  long simulations() const { return simulations_; }

 private:
  const FitProblem& problem_;
  const FitSettings& settings_;
  std::atomic<long> simulations_{0};
};

// The weighted residuals of outputs: (simulated − measured) / σ_k over the window, output by
// output.
class Residuals {
 public:
  explicit Residuals(const FitData& data) : data_(data), sigma_(data.outputs.size(), 1.0) {}

  std::size_t size() const { return data_.outputs.size() * data_.window_size(); }
  std::vector<double>& sigma() { return sigma_; }
  const std::vector<double>& sigma() const { return sigma_; }

  void fill(const Outputs& sim, double* r) const {
    std::size_t at = 0;
    for (std::size_t k = 0; k < sim.size(); ++k) {
      for (std::size_t i = data_.first; i < data_.t_s.size(); ++i) {
        r[at++] = (sim[k][i] - data_.measured[k][i]) / sigma_[k];
      }
    }
  }
  std::vector<double> of(const Outputs& sim) const {
    std::vector<double> r(size());
    fill(sim, r.data());
    return r;
  }
  /// The RMS of measured − simulated per output, in its unit.
  std::vector<double> rms(const Outputs& sim) const {
    std::vector<double> out;
    for (std::size_t k = 0; k < sim.size(); ++k) {
      double ss = 0.0;
      for (std::size_t i = data_.first; i < data_.t_s.size(); ++i) {
        const double d = sim[k][i] - data_.measured[k][i];
        ss += d * d;
      }
      out.push_back(std::sqrt(ss / static_cast<double>(data_.window_size())));
    }
    return out;
  }
  /// The negative log-likelihood up to a constant, each unknown noise at its best value:
  /// N_k log(RMS_k) for an output whose noise is estimated, SSR_k / 2σ_k² for a given one.
  double score(const Outputs& sim) const {
    const auto r = rms(sim);
    const double n = static_cast<double>(data_.window_size());
    double s = 0.0;
    for (std::size_t k = 0; k < r.size(); ++k) {
      const double given = data_.outputs[k].sigma;
      s += std::isnan(given) ? n * std::log(std::max(r[k], 1e-300))
                             : 0.5 * n * r[k] * r[k] / (given * given);
    }
    return s;
  }

 private:
  const FitData& data_;
  std::vector<double> sigma_;
};

// The cost for Ceres: one residual block, its Jacobian by forward differences (backward at
// the upper bound) whose runs go on threads together.
class SimulationCost final : public ceres::CostFunction {
 public:
  SimulationCost(Runs& runs, const Residuals& residuals, std::size_t n)
      : runs_(runs), residuals_(residuals), n_(n) {
    set_num_residuals(static_cast<int>(residuals.size()));
    mutable_parameter_block_sizes()->push_back(static_cast<int>(n));
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const Point u(parameters[0], parameters[0] + n_);
    const bool jacobian = jacobians != nullptr && jacobians[0] != nullptr;
    std::vector<Point> points;
    const bool cached = cache_ && cache_->first == u;
    if (!cached) points.push_back(u);
    if (jacobian) {
      for (std::size_t j = 0; j < n_; ++j) {
        Point v = u;
        v[j] += u[j] + kStep <= 1.0 ? kStep : -kStep;
        points.push_back(v);
      }
    }
    std::vector<std::optional<Outputs>> out;
    try {
      if (!points.empty()) out = runs_.run(points);
    } catch (const Interrupted&) {
      return false;  // the callback aborts the solve at its next iteration
    }
    if (!cached) {
      if (!out[0]) return false;
      cache_.emplace(u, residuals_.of(*out[0]));
    }
    const std::vector<double>& r0 = cache_->second;
    std::copy(r0.begin(), r0.end(), residuals);
    if (!jacobian) return true;
    const std::size_t m = r0.size();
    // A step that makes no valid plant (A_s stepped past A_f) is taken the other way.
    std::vector<double> h(n_);
    std::vector<Point> again;
    std::vector<std::size_t> which;
    for (std::size_t j = 0; j < n_; ++j) {
      h[j] = u[j] + kStep <= 1.0 ? kStep : -kStep;
      if (!out[(cached ? 0 : 1) + j]) {
        h[j] = -h[j];
        Point v = u;
        v[j] += h[j];
        again.push_back(v);
        which.push_back(j);
      }
    }
    std::vector<std::optional<Outputs>> retried;
    try {
      if (!again.empty()) retried = runs_.run(again);
    } catch (const Interrupted&) {
      return false;
    }
    for (std::size_t j = 0; j < n_; ++j) {
      const auto at = std::find(which.begin(), which.end(), j);
      const auto& o = at == which.end() ? out[(cached ? 0 : 1) + j]
                                        : retried[static_cast<std::size_t>(at - which.begin())];
      if (!o) return false;
      const std::vector<double> r = residuals_.of(*o);
      for (std::size_t i = 0; i < m; ++i) jacobians[0][i * n_ + j] = (r[i] - r0[i]) / h[j];
    }
    return true;
  }

 private:
  Runs& runs_;
  const Residuals& residuals_;
  std::size_t n_;
  mutable std::optional<std::pair<Point, std::vector<double>>> cache_;
};

class Progress final : public ceres::IterationCallback {
 public:
  Progress(const FitSettings& s, const Runs& runs) : settings_(s), runs_(runs) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& it) override {
    if (settings_.stop && settings_.stop->load()) return ceres::SOLVER_ABORT;
    if (settings_.progress) settings_.progress({"local", runs_.simulations(), it.cost});
    return ceres::SOLVER_CONTINUE;
  }

 private:
  const FitSettings& settings_;
  const Runs& runs_;
};

// Seeded Latin hypercube: `count` points, each parameter's range cut into `count` strata.
std::vector<Point> latin_hypercube(std::size_t count, std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Point> points(count, Point(n));
  for (std::size_t j = 0; j < n; ++j) {
    std::vector<std::size_t> strata(count);
    std::iota(strata.begin(), strata.end(), 0);
    std::shuffle(strata.begin(), strata.end(), rng);
    for (std::size_t i = 0; i < count; ++i) {
      points[i][j] = (static_cast<double>(strata[i]) + unit(rng)) / static_cast<double>(count);
    }
  }
  return points;
}

void check_stop(const FitSettings& s) {
  if (s.stop && s.stop->load()) throw Interrupted(0.0);
}

}  // namespace

FitResult fit(const FitProblem& problem, const FitSettings& settings) {
  // Ceres reports through glog on standard error; the fit reports what matters itself.
  static std::once_flag quiet;
  std::call_once(quiet, [] { FLAGS_minloglevel = google::GLOG_FATAL; });
  const auto started = std::chrono::steady_clock::now();
  const FitData& data = problem.data();
  const auto& params = problem.parameters();
  const std::size_t n = params.size();
  if (n == 0) throw FitError("--param: give at least one parameter to fit");
  Runs runs(problem, settings);
  Residuals residuals(data);
  auto report = [&](const char* stage, double cost) {
    if (settings.progress) settings.progress({stage, runs.simulations(), cost});
  };

  // The multi-start phase: the scenario's own values (as given, and held to the ranges) and
  // a Latin hypercube, all run at once; the best by likelihood starts the local phase.
  Point own(n), held(n);
  for (std::size_t j = 0; j < n; ++j) {
    own[j] = (problem.base_value(j) - params[j].lo) / (params[j].hi - params[j].lo);
    held[j] = std::clamp(own[j], 0.0, 1.0);
  }
  const std::size_t count =
      settings.starts > 0 ? static_cast<std::size_t>(settings.starts) : 4 + 2 * n;
  std::vector<Point> points{own, held};
  for (auto& p : latin_hypercube(count, n, settings.seed)) points.push_back(p);
  report("start", NAN);
  const auto first = runs.run(points);
  check_stop(settings);
  std::optional<std::size_t> best;
  for (std::size_t i = 1; i < points.size(); ++i) {
    if (first[i] && (!best || residuals.score(*first[i]) < residuals.score(*first[*best]))) {
      best = i;
    }
  }
  if (!best) {
    throw FitError(
        "no point of the ranges gives a plant the solver can run: check --param's "
        "ranges (A_f above A_s, M_s above M_f)");
  }
  FitResult result;
  result.starts = static_cast<int>(points.size()) - 1;
  Point u = points[*best];

  // The local phase, in rounds: the noise of each output whose noise is not given is its
  // residual's RMS at the round's start, until it settles.
  Outputs at_u = *first[*best];
  ceres::Solver::Summary summary;
  for (int round = 0; round < std::max(1, settings.noise_rounds); ++round) {
    const auto rms = residuals.rms(at_u);
    bool settled = round > 0;
    for (std::size_t k = 0; k < rms.size(); ++k) {
      const double given = data.outputs[k].sigma;
      const double next = std::isnan(given) ? std::max(rms[k], 1e-12) : given;
      if (std::abs(next - residuals.sigma()[k]) > 0.05 * next) settled = false;
      residuals.sigma()[k] = next;
    }
    if (settled) break;
    SimulationCost cost(runs, residuals, n);
    Progress progress(settings, runs);
    ceres::Problem::Options po;
    po.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    ceres::Problem cp(po);
    cp.AddResidualBlock(&cost, nullptr, u.data());
    for (std::size_t j = 0; j < n; ++j) {
      cp.SetParameterLowerBound(u.data(), static_cast<int>(j), 0.0);
      cp.SetParameterUpperBound(u.data(), static_cast<int>(j), 1.0);
    }
    ceres::Solver::Options o;
    o.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
    o.linear_solver_type = ceres::DENSE_QR;
    o.max_num_iterations = settings.max_iterations;
    o.function_tolerance = 1e-9;
    o.parameter_tolerance = 1e-7;
    o.gradient_tolerance = 1e-12;
    o.logging_type = ceres::SILENT;
    o.callbacks.push_back(&progress);
    o.update_state_every_iteration = true;
    ceres::Solve(o, &cp, &summary);
    check_stop(settings);
    result.iterations += static_cast<int>(summary.iterations.size());
    const auto now = runs.run({u});
    if (!now[0]) throw FitError("the solver failed at the fitted values: " + summary.message);
    at_u = *now[0];
  }
  result.termination = ceres::TerminationTypeToString(summary.termination_type);

  // Intervals, correlations and warnings at the optimum (fit_intervals.cpp).
  report("interval", summary.final_cost);
  describe_optimum(
      problem, u, [&](const std::vector<Point>& p) { return runs.run(p); },
      [&](const Outputs& o) { return residuals.of(o); }, result);
  check_stop(settings);
  const auto rms = residuals.rms(at_u);
  const auto rms_start = first[0] ? residuals.rms(*first[0]) : std::vector<double>(rms.size(), NAN);
  for (std::size_t k = 0; k < rms.size(); ++k) {
    OutputFit of;
    of.column = data.outputs[k].column;
    of.sigma = residuals.sigma()[k];
    of.sigma_given = !std::isnan(data.outputs[k].sigma);
    of.rms_residual = rms[k];
    of.rms_at_start = rms_start[k];
    result.outputs.push_back(of);
  }
  result.fitted = at_u;
  const auto r = residuals.of(at_u);
  result.cost = 0.5 * std::inner_product(r.begin(), r.end(), r.begin(), 0.0);
  result.simulations = runs.simulations();
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

}  // namespace smarm
