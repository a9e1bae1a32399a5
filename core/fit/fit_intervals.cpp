#include "core/fit/fit_intervals.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include <Eigen/Dense>

#include "core/base/text.hpp"

namespace smarm {
namespace {

using Point = std::vector<double>;

constexpr double kStep = 1e-3;              // the central difference's step on a scaled parameter
constexpr double kZ95 = 1.959963984540054;  // the normal distribution's 97.5 % quantile
// Forward and backward differences further apart than this (relative) are a kink.
constexpr double kKink = 0.25;
// Correlations beyond this say two parameters cannot be told apart.
constexpr double kCorrelated = 0.95;
// A scaled value this close to 0 or 1 sits on its bound.
constexpr double kAtBound = 1e-3;

std::string two_places(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", x);
  return buf;
}

double cost_of(const std::vector<double>& r) {
  return 0.5 * std::inner_product(r.begin(), r.end(), r.begin(), 0.0);
}

Eigen::VectorXd difference(const std::vector<double>& a, const std::vector<double>& b, double h) {
  Eigen::VectorXd d(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) d[i] = (a[i] - b[i]) / h;
  return d;
}

// Where along parameter j, the others held, the cost rises by half of χ²₁(95 %) from `c0`:
// the distance from u[j] on each side (to the bound when it does not rise that far).
double profile_half_width(const Point& u, std::size_t j, double c0, const FitRuns& runs,
                          const FitResiduals& residuals) {
  const double target = c0 + 0.5 * kChi2_95_1;
  double lo_in = u[j], lo_out = 0.0, hi_in = u[j], hi_out = 1.0;  // in: below target
  auto at = [&](double a, double b) {
    Point pa = u, pb = u;
    pa[j] = a;
    pb[j] = b;
    const auto out = runs({pa, pb});
    auto c = [&](const auto& o) { return o ? cost_of(residuals(*o)) : INFINITY; };
    return std::pair{c(out[0]), c(out[1])};
  };
  const auto [c_lo, c_hi] = at(lo_out, hi_out);
  const bool lo_open = c_lo < target, hi_open = c_hi < target;
  if (lo_open) lo_in = lo_out;
  if (hi_open) hi_in = hi_out;
  for (int k = 0; k < 12 && !(lo_open && hi_open); ++k) {
    const double a = 0.5 * (lo_in + lo_out), b = 0.5 * (hi_in + hi_out);
    const auto [ca, cb] = at(a, b);
    (ca < target ? lo_in : lo_out) = a;
    (cb < target ? hi_in : hi_out) = b;
  }
  return std::max(u[j] - 0.5 * (lo_in + lo_out), 0.5 * (hi_in + hi_out) - u[j]);
}

}  // namespace

void describe_optimum(const FitProblem& problem, const std::vector<double>& u, const FitRuns& runs,
                      const FitResiduals& residuals, FitResult& result) {
  const auto& params = problem.parameters();
  const std::size_t n = u.size();
  std::vector<Point> points{u};
  std::vector<double> up(n), down(n);
  for (std::size_t j = 0; j < n; ++j) {
    up[j] = std::min(kStep, 1.0 - u[j]);
    down[j] = std::min(kStep, u[j]);
    Point a = u, b = u;
    a[j] += up[j];
    b[j] -= down[j];
    points.push_back(a);
    points.push_back(b);
  }
  const auto out = runs(points);
  if (!out[0]) throw FitError("the solver failed at the fitted values");
  const std::vector<double> r0 = residuals(*out[0]);
  const double c0 = cost_of(r0);
  const auto m = static_cast<Eigen::Index>(r0.size());
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(m, static_cast<Eigen::Index>(n));
  std::vector<bool> kink(n, false);
  for (std::size_t j = 0; j < n; ++j) {
    const auto& plus = out[1 + 2 * j];
    const auto& minus = out[2 + 2 * j];
    const bool has_up = plus && up[j] > 0.0, has_down = minus && down[j] > 0.0;
    if (has_up && has_down) {
      const auto rp = residuals(*plus), rm = residuals(*minus);
      const Eigen::VectorXd f = difference(rp, r0, up[j]), b = difference(r0, rm, down[j]);
      const double scale = std::max(f.norm(), b.norm());
      kink[j] = scale > 0.0 && (f - b).norm() > kKink * scale;
      // At a kink the central difference averages two slopes, which may cancel (a V-shaped
      // cost reads as flat): the shallower side stands for it, the conservative one; its
      // interval comes from the profile below.
      J.col(static_cast<Eigen::Index>(j)) = !kink[j] ? difference(rp, rm, up[j] + down[j])
                                            : f.norm() < b.norm() ? f
                                                                  : b;
    } else if (has_up) {
      J.col(static_cast<Eigen::Index>(j)) = difference(residuals(*plus), r0, up[j]);
    } else if (has_down) {
      J.col(static_cast<Eigen::Index>(j)) = difference(r0, residuals(*minus), down[j]);
    }
  }
  const Eigen::MatrixXd A = J.transpose() * J;

  // Which parameters the log identifies: not one the outputs ignore, and not one of a set
  // whose effects cancel (the scaled normal matrix's smallest eigenvalue vanishing).
  std::vector<std::string> reason(n);
  const double biggest = A.diagonal().maxCoeff();
  for (std::size_t j = 0; j < n; ++j) {
    const auto jj = static_cast<Eigen::Index>(j);
    if (!(A(jj, jj) > 1e-16 * biggest) || !(A(jj, jj) > 0.0)) {
      reason[j] = "the outputs do not change with it";
    }
  }
  Eigen::MatrixXd C;
  std::vector<std::size_t> kept;
  while (true) {
    kept.clear();
    for (std::size_t j = 0; j < n; ++j) {
      if (reason[j].empty()) kept.push_back(j);
    }
    if (kept.empty()) break;
    const auto k = static_cast<Eigen::Index>(kept.size());
    Eigen::MatrixXd S(k, k);
    for (Eigen::Index a = 0; a < k; ++a) {
      for (Eigen::Index b = 0; b < k; ++b) {
        S(a, b) = A(static_cast<Eigen::Index>(kept[a]), static_cast<Eigen::Index>(kept[b]));
      }
    }
    const Eigen::VectorXd d = S.diagonal().cwiseSqrt().cwiseInverse();
    const Eigen::MatrixXd R = d.asDiagonal() * S * d.asDiagonal();
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(R);
    if (eig.eigenvalues()(0) > 1e-10 * eig.eigenvalues()(k - 1)) {
      C = d.asDiagonal() * eig.eigenvectors() * eig.eigenvalues().cwiseInverse().asDiagonal() *
          eig.eigenvectors().transpose() * d.asDiagonal();
      break;
    }
    Eigen::Index worst = 0;
    eig.eigenvectors().col(0).cwiseAbs().maxCoeff(&worst);
    reason[kept[static_cast<std::size_t>(worst)]] = "its effect on the outputs is another's";
  }

  result.estimates.clear();
  for (std::size_t j = 0; j < n; ++j) {
    FitEstimate e;
    e.key = params[j].key;
    e.unit = std::string(params[j].info->unit);
    e.lo = params[j].lo;
    e.hi = params[j].hi;
    e.value = e.lo + u[j] * (e.hi - e.lo);
    e.at_bound = u[j] < kAtBound || u[j] > 1.0 - kAtBound;
    e.identified = false;
    e.half_width_95 = NAN;
    result.estimates.push_back(e);
  }
  std::vector<double> scaled_half(n, NAN);
  for (std::size_t a = 0; a < kept.size(); ++a) {
    const auto aa = static_cast<Eigen::Index>(a);
    scaled_half[kept[a]] = kZ95 * std::sqrt(C(aa, aa));
  }
  for (std::size_t j = 0; j < n; ++j) {
    if (!reason[j].empty()) continue;
    FitEstimate& e = result.estimates[j];
    double h = scaled_half[j];
    if (kink[j]) {
      h = profile_half_width(u, j, c0, runs, residuals);
      e.interval_method = "profile";
    }
    if (!(h < 1.0)) {
      reason[j] = "its 95 % interval would be wider than its range";
      continue;
    }
    e.identified = true;
    e.half_width_95 = h * (e.hi - e.lo);
  }

  result.correlation.assign(n, std::vector<double>(n, NAN));
  for (std::size_t a = 0; a < kept.size(); ++a) {
    for (std::size_t b = 0; b < kept.size(); ++b) {
      const auto aa = static_cast<Eigen::Index>(a), bb = static_cast<Eigen::Index>(b);
      result.correlation[kept[a]][kept[b]] = C(aa, bb) / std::sqrt(C(aa, aa) * C(bb, bb));
    }
  }

  auto& w = result.warnings;
  w.clear();
  for (std::size_t j = 0; j < n; ++j) {
    if (!reason[j].empty()) {
      w.push_back(params[j].key + " is not identified by this log: " + reason[j] +
                  " (fix it, or fit it to an experiment that moves it; docs/identification.md)");
    }
  }
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = a + 1; b < n; ++b) {
      const double rho = result.correlation[a][b];
      if (std::abs(rho) > kCorrelated) {
        w.push_back(params[a].key + " and " + params[b].key +
                    " cannot be told apart from this log (correlation " + two_places(rho) +
                    "): their intervals hold only together");
      }
    }
  }
  for (std::size_t j = 0; j < n; ++j) {
    const FitEstimate& e = result.estimates[j];
    if (e.at_bound) {
      const bool low = u[j] < 0.5;
      w.push_back(e.key + " sits at its " + (low ? "lower" : "upper") + " bound " +
                  num(low ? e.lo : e.hi) + ": widen its range (--param " + e.key +
                  "=LO:HI) or the model does not describe the log there");
    }
  }
}

}  // namespace smarm
