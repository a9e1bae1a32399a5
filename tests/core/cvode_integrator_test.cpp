// The integrator on linear systems with a closed-form solution, at every state size it accepts:
// the sizes compiled for their size (7 to 9) and those solved at a size known at run time.
#include "core/solve/cvode_integrator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <span>
#include <string>
#include <vector>

namespace {

// Pairs of damped oscillators, (u, v)' = (−a u + w v, −w u − a v), and for an odd size one
// decay, y' = −a y. The rates reach 8000 /s, so the Newton iteration and its LU carry the step.
class DampedOscillators final : public smarm::OdeSystem {
 public:
  explicit DampedOscillators(int n) : n_(n) {}
  int size() const override { return n_; }
  int num_roots() const override { return 0; }
  static double rate(int pair) { return 0.5 * std::pow(4.0, pair); }
  static double frequency(int pair) { return 1.0 + 0.7 * pair; }
  void rhs(double, std::span<const double> y, std::span<double> ydot) override {
    for (int p = 0; 2 * p + 1 < n_; ++p) {
      const double u = y[2 * p], v = y[2 * p + 1];
      ydot[2 * p] = -rate(p) * u + frequency(p) * v;
      ydot[2 * p + 1] = -frequency(p) * u - rate(p) * v;
    }
    if (n_ % 2 == 1) ydot[n_ - 1] = -3.0 * y[n_ - 1];
  }
  void roots(double, std::span<const double>, std::span<double>) override {}
  // The solution at t from u = v = 1 and y = 1.
  std::vector<double> exact(double t) const {
    std::vector<double> y(static_cast<std::size_t>(n_));
    for (int p = 0; 2 * p + 1 < n_; ++p) {
      const double decay = std::exp(-rate(p) * t), c = std::cos(frequency(p) * t),
                   s = std::sin(frequency(p) * t);
      y[static_cast<std::size_t>(2 * p)] = decay * (c + s);
      y[static_cast<std::size_t>(2 * p + 1)] = decay * (c - s);
    }
    if (n_ % 2 == 1) y.back() = std::exp(-3.0 * t);
    return y;
  }

 private:
  int n_;
};

TEST(CvodeIntegrator, SolvesLinearSystemsOfEverySizeToTheirClosedForm) {
  for (int n = 1; n <= 16; ++n) {
    DampedOscillators system(n);
    smarm::IntegratorSettings settings;
    settings.rtol = 1e-10;
    settings.atol = 1e-12;
    smarm::CvodeIntegrator cvode(system, settings);
    cvode.reinit(0.0, std::vector<double>(static_cast<std::size_t>(n), 1.0));
    for (double t_out : {0.37, 1.0, 2.5}) {
      while (cvode.reached() < t_out) cvode.step(t_out, 10.0);
      std::vector<double> y(static_cast<std::size_t>(n));
      cvode.interpolate(t_out, y);
      const std::vector<double> exact = system.exact(t_out);
      for (std::size_t i = 0; i < y.size(); ++i) {
        EXPECT_NEAR(y[i], exact[i], 1e-8) << "size " << n << ", state " << i << ", t = " << t_out;
      }
    }
    EXPECT_GT(cvode.counters().linear_setups, 0) << "size " << n << ": no Newton matrix";
  }
}

TEST(CvodeIntegrator, RefusesAStateLargerThanItsLinearSolver) {
  DampedOscillators system(17);
  try {
    smarm::CvodeIntegrator cvode(system, smarm::IntegratorSettings{});
    FAIL() << "a state of 17 numbers was accepted";
  } catch (const smarm::SolverError& e) {
    EXPECT_NE(std::string(e.what()).find("17"), std::string::npos) << e.what();
  }
}

// The same oscillators with their Jacobian, the constant matrix of the rates above.
class OscillatorsWithJacobian final : public smarm::OdeSystem {
 public:
  explicit OscillatorsWithJacobian(int n) : plain_(n), n_(n) {}
  int size() const override { return n_; }
  int num_roots() const override { return 0; }
  void rhs(double t, std::span<const double> y, std::span<double> ydot) override {
    plain_.rhs(t, y, ydot);
  }
  void roots(double, std::span<const double>, std::span<double>) override {}
  bool has_jacobian() const override { return true; }
  void jacobian(double, std::span<const double>, std::span<const double>,
                std::span<double> J) override {
    ++calls;
    std::fill(J.begin(), J.end(), 0.0);
    auto at = [&](int i, int j) -> double& { return J[static_cast<std::size_t>(i + n_ * j)]; };
    for (int p = 0; 2 * p + 1 < n_; ++p) {
      at(2 * p, 2 * p) = at(2 * p + 1, 2 * p + 1) = -DampedOscillators::rate(p);
      at(2 * p, 2 * p + 1) = DampedOscillators::frequency(p);
      at(2 * p + 1, 2 * p) = -DampedOscillators::frequency(p);
    }
    if (n_ % 2 == 1) at(n_ - 1, n_ - 1) = -3.0;
  }
  std::vector<double> exact(double t) const { return plain_.exact(t); }
  long calls = 0;

 private:
  DampedOscillators plain_;
  int n_;
};

// A system with its own Jacobian gets it called (CVodeSetJacFn) and spends no right-hand side
// on differences; with analytic_jacobian off, CVODE forms it by differences again. Either way
// the solution is the closed form.
TEST(CvodeIntegrator, TakesTheSystemsOwnJacobianWhereItHasOne) {
  for (const bool analytic : {true, false}) {
    for (int n : {3, 8, 11}) {
      OscillatorsWithJacobian system(n);
      smarm::IntegratorSettings settings;
      settings.rtol = 1e-10;
      settings.atol = 1e-12;
      settings.analytic_jacobian = analytic;
      smarm::CvodeIntegrator cvode(system, settings);
      cvode.reinit(0.0, std::vector<double>(static_cast<std::size_t>(n), 1.0));
      while (cvode.reached() < 2.5) cvode.step(2.5, 10.0);
      std::vector<double> y(static_cast<std::size_t>(n));
      cvode.interpolate(2.5, y);
      const std::vector<double> exact = system.exact(2.5);
      for (int i = 0; i < n; ++i) {
        EXPECT_NEAR(y[static_cast<std::size_t>(i)], exact[static_cast<std::size_t>(i)], 1e-8)
            << "size " << n << ", state " << i;
      }
      const smarm::IntegratorCounters c = cvode.counters();
      EXPECT_GT(c.jacobian_evals, 0);
      if (analytic) {
        EXPECT_EQ(system.calls, c.jacobian_evals) << n;
        EXPECT_EQ(c.jacobian_rhs_evals, 0) << n;
      } else {
        EXPECT_EQ(system.calls, 0) << n;
        EXPECT_EQ(c.jacobian_rhs_evals, n * c.jacobian_evals) << n;
      }
    }
  }
}

}  // namespace
