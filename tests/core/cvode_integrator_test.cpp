// The integrator on linear systems with a closed-form solution, at every state size it accepts:
// the sizes compiled for their size (7 to 9) and those solved at a size known at run time.
#include "core/solve/cvode_integrator.hpp"

#include <gtest/gtest.h>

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

}  // namespace
