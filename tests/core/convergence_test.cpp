// The hybrid model is well posed (docs/model.md §6, "Convergence"): as the solver's
// tolerances go to zero the runs approach one trajectory, the defaults are within 0.1° RMS
// of it on every preset and in the hard regimes (latent heat, warm air), no numerical
// setting decides an outcome (a decade either way moves θ by less than 0.1° RMS, CVODE's step
// rule by less than 0.02°), and under the stress-driven rule nothing moves at all when the
// output grid or the tolerances change.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/model/plant.hpp"
#include "core/scenario/presets.hpp"
#include "core/sim/simulator.hpp"

namespace smarm {
namespace {

// Far tighter than the defaults; itself within 0.005° RMS of tighter still (the study).
SolverSettings tight() {
  SolverSettings s;
  s.rtol = 1e-10;
  s.atol = 1e-12;
  s.max_step_s = 0.005;
  return s;
}

std::vector<double> theta(const Scenario& s) {
  std::vector<double> out;
  for (const Sample& x : Simulator(s).run_to_end()) out.push_back(x.theta_deg);
  return out;
}

double rms_difference(const std::vector<double>& a, const std::vector<double>& b) {
  EXPECT_EQ(a.size(), b.size());
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(sum / static_cast<double>(a.size()));
}

struct Case {
  std::string name;
  Scenario scenario;
};

std::vector<Case> cases() {
  std::vector<Case> c;
  for (const auto& p : presets()) c.push_back({std::string(p.name), load_preset(p.name)});
  Scenario latent = load_preset("paper-tracking");
  latent.plant.latent_heat = true;
  latent.plant.T_amb_C = 30.0;
  c.push_back({"paper-tracking, latent heat, 30 °C air", latent});
  Scenario warm = latent;
  warm.plant.T_amb_C = 40.0;
  c.push_back({"paper-tracking, latent heat, 40 °C air", warm});
  Scenario step = load_preset("step");
  step.plant.latent_heat = true;
  c.push_back({"step, latent heat", step});
  return c;
}

TEST(Convergence, DefaultTolerancesAreWithinATenthOfADegreeOfTheLimit) {
  for (const Case& c : cases()) {
    Scenario t = c.scenario;
    t.solver = tight();
    const double d = rms_difference(theta(c.scenario), theta(t));
    EXPECT_LT(d, 0.1) << c.name << ": " << d << "° RMS from the tight-tolerance run";
  }
}

// The one numerical setting of the event logic, a decade either way.
TEST(Convergence, TheSwitchHysteresisDecidesNothing) {
  for (const Case& c : cases()) {
    if (c.name.starts_with("paper-hysteresis") || c.name.starts_with("step")) continue;
    Scenario base = c.scenario;
    base.solver = tight();
    const auto reference = theta(base);
    for (double factor : {0.1, 10.0}) {
      Scenario s = base;
      s.solver.switch_hysteresis *= factor;
      const double d = rms_difference(reference, theta(s));
      EXPECT_LT(d, 0.1) << c.name << ", hysteresis × " << factor << ": " << d << "° RMS";
    }
  }
}

// A converged result does not depend on how the solver chooses its steps: CVODE's own rule
// (a step kept until it may grow 1.5-fold) and a lazier one land where the default does. At
// the earlier defaults (atol 1e-10) they did not: paper-tracking moved 0.18°, the other
// outcome of a grazing (docs/model.md §6).
TEST(Convergence, TheStepRuleDecidesNothing) {
  for (const Case& c : cases()) {
    const auto reference = theta(c.scenario);
    for (double growth : {1.5, 3.0}) {
      Scenario s = c.scenario;
      s.solver.step_growth = growth;
      const double d = rms_difference(reference, theta(s));
      EXPECT_LT(d, 0.02) << c.name << ", step growth " << growth << ": " << d << "° RMS";
    }
  }
}

TEST(Convergence, UnderTheStressRuleTheGridAndTolerancesMoveNothing) {
  Scenario s = load_preset("paper-tracking-stress-rule");
  const auto base = theta(s);
  // Half the output interval: every other sample is the same instant.
  Scenario fine = s;
  fine.output_rate_hz = 200.0;
  const auto f = theta(fine);
  std::vector<double> every_other;
  for (std::size_t i = 0; i < f.size(); i += 2) every_other.push_back(f[i]);
  EXPECT_LT(rms_difference(base, every_other), 0.01);
  Scenario t = s;
  t.solver = tight();
  EXPECT_LT(rms_difference(base, theta(t)), 0.01);
}

TEST(Convergence, StressRuleReproducesTheReferenceFigures) {
  // Reference implementation figures for the stress-driven rule: RMS 4.1°, peak 9.8° over
  // t ≥ 120 s (against 1.0° and 3.1° with the paper's rule).
  const auto samples = Simulator(load_preset("paper-tracking-stress-rule")).run_to_end();
  double sum = 0.0;
  double peak = 0.0;
  int n = 0;
  for (const Sample& x : samples) {
    if (x.t_s < 120.0) continue;
    sum += x.error_deg * x.error_deg;
    peak = std::max(peak, std::abs(x.error_deg));
    ++n;
  }
  EXPECT_NEAR(std::sqrt(sum / n), 4.1, 0.2);
  EXPECT_NEAR(peak, 9.8, 0.3);
}

// A branch past its take-over point jumps to the self-consistent ξ⁺ = branch(T⁺, σ⁺), with
// σ⁺ = σ + ∫ Ω(ξ) dξ at fixed T and ε (eq. 9 over an instant).
TEST(Convergence, AJumpLandsOnTheBranchAtTheSelfConsistentStress) {
  for (const bool latent : {false, true}) {
    PlantParameters p;
    p.latent_heat = latent;
    Plant plant(p);
    // Holding ξ = 1 at x_A = 93 °C (past A_s = 88 °C) while heating.
    PlantState x;
    x.T_C = 113.0;
    x.sigma_Pa = 200e6;
    const double sigma0 = x.sigma_Pa;
    const double T0 = x.T_C;
    plant.settle_modes(x, 6.0);
    const double xi = plant.martensite_fraction(x);
    ASSERT_LT(xi, 0.99) << "it jumped";
    EXPECT_NEAR(xi, xi_heating(p, 1.0, x.T_C, x.sigma_Pa).xi, 1e-9) << "onto the branch";
    // ∫ Ω dξ from 1 to ξ⁺, Ω = −ε_L (ξ E_M + (1 − ξ) E_A), plus Θ ΔT with latent heat.
    const double omega_integral =
        -p.eps_L * (p.E_A_Pa * (xi - 1.0) + 0.5 * (p.E_M_Pa - p.E_A_Pa) * (xi * xi - 1.0));
    EXPECT_NEAR(x.sigma_Pa - sigma0, omega_integral + p.Theta_Pa_per_K * (x.T_C - T0),
                1e-6 * std::abs(omega_integral));
    if (latent) {
      // The jump absorbs its latent heat at once: m c_p ΔT = ΔH(σ) V_w Δξ.
      const double mc = p.wire_mass_kg() * p.c_p_J_per_kgK;
      EXPECT_LT(x.T_C, T0);
      EXPECT_NEAR(mc * (x.T_C - T0), x.latent_J, 1e-9);
      EXPECT_NEAR(x.latent_J, plant.latent_heat_J(0.5 * (sigma0 + x.sigma_Pa)) * (xi - 1.0),
                  0.01 * std::abs(x.latent_J));
    } else {
      EXPECT_EQ(x.T_C, T0);
    }
  }
}

}  // namespace
}  // namespace smarm
