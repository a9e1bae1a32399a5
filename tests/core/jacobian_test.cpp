// The analytic Jacobian (docs/model.md §3.8, §4.6) against difference quotients of the
// right-hand side itself: the plant's partials on random states of every mode (holding,
// each branch following, slack and taut, in contact with either stop), with latent heat on
// and off and under both branch rules; and the whole system's, plant and law chained through
// the actuator, along runs of every law as the presets have them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "core/model/plant.hpp"
#include "core/scenario/presets.hpp"
#include "core/sim/simulator.hpp"

namespace smarm {
namespace {

// Whether `analytic` is the derivative of f at x along one variable (step h): it must agree
// with the difference quotient from at least one side, and with the central one where the
// two sides agree (no corner of f within h). `scale` is the size of the row's derivatives
// (times h, what a difference resolves).
::testing::AssertionResult is_derivative(const std::function<double(double)>& f, double x, double h,
                                         double analytic, double scale) {
  const double f0 = f(x), fp = f(x + h), fm = f(x - h);
  const double forward = (fp - f0) / h, backward = (f0 - fm) / h, central = (fp - fm) / (2 * h);
  const double tol = 1e-6 * scale + 1e-9 * std::abs(f0) / h;
  const bool smooth =
      std::abs(forward - backward) <= 4 * tol + 1e-3 * (std::abs(forward) + std::abs(backward));
  const bool ok = smooth
                      ? std::abs(analytic - central) <= tol + std::abs(forward - backward)
                      : std::abs(analytic - forward) <= tol || std::abs(analytic - backward) <= tol;
  if (ok) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "analytic " << analytic << ", differences " << backward << " / " << central << " / "
         << forward << " (scale " << scale << ")";
}

std::string mode_name(const PlantModes& m, const PlantParameters& p) {
  std::string s = p.latent_heat ? "latent, " : "no latent, ";
  s += p.branch_rule == BranchRule::temperature ? "temperature rule, " : "shifted rule, ";
  if (!m.phase.following) {
    s += "holding";
  } else {
    s += m.phase.branch == Direction::heating ? "heating" : "cooling";
  }
  s += m.slack ? ", slack" : ", taut";
  return s;
}

TEST(PlantJacobian, MatchesDifferencesOnRandomStatesOfEveryMode) {
  std::mt19937_64 rng(25);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * u01(rng); };
  std::map<std::string, int> seen;
  int contacts = 0, checked = 0;
  for (int trial = 0; trial < 40000 && checked < 4000; ++trial) {
    PlantParameters p;
    p.latent_heat = trial % 2 == 1;
    p.branch_rule =
        (trial / 2) % 2 == 0 ? BranchRule::temperature : BranchRule::shifted_temperature;
    Plant plant(p);
    // Heat part of the way through the transformation first, so the cooling branch has
    // something to undo; then settle at a random state under a random voltage.
    PlantState pre{uniform(85.0, 120.0), uniform(0.0, 200e6), 0.3, 0.0, 1.0};
    plant.settle_modes(pre, 6.0);
    plant.settle_modes(pre, 0.0);  // unpowered there: the heating branch lets go, ξ holds
    PlantState x{uniform(20.0, 200.0), u01(rng) < 0.15 ? 0.0 : uniform(0.0, 600e6),
                 uniform(-0.02, 1.52), uniform(-1.0, 1.0), pre.xi};
    double V = u01(rng) < 0.3 ? 0.0 : uniform(0.0, 10.0);
    if (trial % 3 == 2) {
      // Unpowered, inside or near the cooling range at its stress.
      x.T_C = uniform(p.M_f_C - 2.0, p.M_s_C + 2.0) + x.sigma_Pa / p.C_M_Pa_per_K;
      V = 0.0;
    }
    plant.settle_modes(x, V);
    const PlantModes& m = plant.modes();
    const std::string name = mode_name(m, p);
    if (seen[name] >= 150 && m.contact == Contact::none) continue;
    ++seen[name];
    contacts += m.contact != Contact::none;
    ++checked;

    const PlantRatePartials J = plant.rate_partials(x, V);
    using P = PlantRatePartials;
    // Each variable with the step its differences take, and the size its derivatives have.
    const std::array<double, P::kColumns> step{1e-6, 1.0, 1e-8, 1e-8, 1e-8};
    const std::array<double, P::kColumns> size{100.0, 1e8, 1.0, 1.0, 10.0};
    for (int row = 0; row < P::kRows; ++row) {
      auto value = [&](const PlantRates& r) {
        switch (row) {
          case P::dT:
            return r.dT_C_per_s;
          case P::dsigma:
            return r.dsigma_Pa_per_s;
          case P::domega:
            return r.domega_rad_per_s2;
          default:
            return r.latent_W;
        }
      };
      double scale = 0.0;
      for (int col = 0; col < P::kColumns; ++col)
        scale = std::max(scale, std::abs(J.d[row][col]) * size[col]);
      for (int col = 0; col < P::kColumns; ++col) {
        auto f = [&](double v) {
          PlantState y = x;
          double W = V;
          switch (col) {
            case P::T:
              y.T_C = v;
              break;
            case P::sigma:
              y.sigma_Pa = v;
              break;
            case P::theta:
              y.theta_rad = v;
              break;
            case P::omega:
              y.omega_rad_s = v;
              break;
            default:
              W = v;
          }
          return value(plant.rates(y, W));
        };
        const double at[] = {x.T_C, x.sigma_Pa, x.theta_rad, x.omega_rad_s, V};
        EXPECT_TRUE(is_derivative(f, at[col], step[col], J.d[row][col], scale / size[col]))
            << name << ", row " << row << ", column " << col << " at T " << x.T_C << ", σ "
            << x.sigma_Pa << ", θ " << x.theta_rad << ", ω " << x.omega_rad_s << ", V " << V;
      }
    }
  }
  // Every branch of every variant, and the stops.
  for (const char* latent : {"latent, ", "no latent, "}) {
    for (const char* rule : {"temperature rule, ", "shifted rule, "}) {
      for (const char* mode :
           {"holding, taut", "holding, slack", "heating, taut", "cooling, taut"}) {
        const std::string name = std::string(latent) + rule + mode;
        EXPECT_GE(seen[name], 20) << name;
      }
    }
  }
  EXPECT_GE(seen["latent, temperature rule, heating, slack"] +
                seen["latent, temperature rule, cooling, slack"] +
                seen["no latent, temperature rule, heating, slack"] +
                seen["no latent, temperature rule, cooling, slack"],
            5);
  EXPECT_GE(contacts, 20);
}

// Along a run of `s`, at `checks` times: the system's Jacobian against differences of its
// right-hand side at the state there and at random states near it.
void check_along_run(Scenario s, int checks, const std::string& what) {
  Simulator sim(s);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Sample> out;
  const double duration = s.duration_s;
  for (int k = 1; k <= checks; ++k) {
    sim.advance_to(duration * k / (checks + 1), out);
    const std::vector<double> y0 = sim.solver_state();
    const auto n = y0.size();
    for (int near = 0; near < 3; ++near) {
      std::vector<double> y = y0;
      if (near > 0) {
        for (double& v : y) v += 1e-7 * (1.0 + std::abs(v)) * u(rng);
      }
      std::vector<double> J(n * n);
      ASSERT_TRUE(sim.solver_jacobian(y, J)) << what;
      std::vector<double> f(n);
      for (std::size_t row = 0; row < n; ++row) {
        double scale = 0.0;
        for (std::size_t col = 0; col < n; ++col)
          scale = std::max(scale, std::abs(J[row + n * col]) * (1.0 + std::abs(y[col])));
        for (std::size_t col = 0; col < n; ++col) {
          auto g = [&](double v) {
            std::vector<double> z = y;
            z[col] = v;
            sim.solver_rhs(z, f);
            return f[row];
          };
          const double h = 1e-8 * (1.0 + std::abs(y[col]));
          EXPECT_TRUE(
              is_derivative(g, y[col], h, J[row + n * col], scale / (1.0 + std::abs(y[col]))))
              << what << " at t " << sim.time_s() << ": ∂f" << row << "/∂y" << col;
        }
      }
    }
  }
}

TEST(SystemJacobian, MatchesDifferencesAlongRunsOfEveryLaw) {
  // The adaptive law of the paper; with projection and anti-windup; PID (back-calculation and
  // clamping), sliding mode and open loop as the comparison presets have them.
  check_along_run(load_preset("paper-tracking"), 24, "adaptive");
  Scenario projected = load_preset("paper-tracking");
  projected.controller.set("projection", 1.0);
  projected.controller.set("anti_windup", 1.0);
  projected.actuator.v_max_V = 4.0;  // so β̂ reaches the limit and is held there
  check_along_run(projected, 24, "adaptive, projection, anti-windup");
  const Scenario compare = load_preset("compare-step");
  for (const ControllerSettings& c : compare.compare) {
    Scenario s = compare;
    s.controller = c;
    s.duration_s = 20.0;
    check_along_run(s, 16, c.type);
  }
  Scenario clamped = compare;
  clamped.controller = compare.compare[1];
  clamped.controller.set("anti_windup", 2.0);  // clamping
  clamped.duration_s = 20.0;
  check_along_run(clamped, 16, "pid, clamping");
  Scenario hysteresis = load_preset("paper-hysteresis");
  hysteresis.duration_s = 240.0;
  check_along_run(hysteresis, 24, "open loop");
  Scenario latent = load_preset("paper-tracking-stress-rule");
  latent.plant.latent_heat = true;
  latent.plant.T_amb_C = 30.0;
  check_along_run(latent, 24, "adaptive, stress rule, latent heat");
}

// solver.analytic_jacobian: CVODE then spends no right-hand side on differences, and the run
// is as converged as the default's (within 0.01° RMS of a tight-tolerance run).
TEST(SystemJacobian, OnRequestCvodeTakesItAndTheRunStaysConverged) {
  Scenario s = load_preset("paper-tracking");
  auto theta_of = [](const Scenario& sc, SolverStats* stats) {
    Simulator sim(sc);
    std::vector<double> out;
    for (const Sample& x : sim.run_to_end()) out.push_back(x.theta_deg);
    if (stats) *stats = sim.stats();
    return out;
  };
  SolverStats by_differences;
  (void)theta_of(s, &by_differences);
  EXPECT_GT(by_differences.jacobian_rhs_evals, 0);
  s.solver.analytic_jacobian = true;
  SolverStats analytic;
  const std::vector<double> theta = theta_of(s, &analytic);
  EXPECT_GT(analytic.jacobian_evals, 0);
  EXPECT_EQ(analytic.jacobian_rhs_evals, 0);
  Scenario tight = load_preset("paper-tracking");
  tight.solver.rtol = 1e-10;
  tight.solver.atol = 1e-12;
  tight.solver.max_step_s = 0.005;
  const std::vector<double> limit = theta_of(tight, nullptr);
  ASSERT_EQ(theta.size(), limit.size());
  double sum = 0.0;
  for (std::size_t i = 0; i < theta.size(); ++i)
    sum += (theta[i] - limit[i]) * (theta[i] - limit[i]);
  EXPECT_LT(std::sqrt(sum / static_cast<double>(theta.size())), 0.01);
}

}  // namespace
}  // namespace smarm
