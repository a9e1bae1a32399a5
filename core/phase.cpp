#include "core/phase.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace smarm {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();
// A phase "changed ξ" when it moved it by more than rounding noise.
constexpr double kXiChangeTolerance = 1e-12;

}  // namespace

double shifted_temperature_C(const PlantParameters& p, Direction d, double T_C, double sigma_Pa) {
  const double C = d == Direction::heating ? p.C_A_Pa_per_K : p.C_M_Pa_per_K;
  return T_C - sigma_Pa / C;
}

BranchValue xi_heating(const PlantParameters& p, double xi_M, double T_C, double sigma_Pa) {
  const double x = shifted_temperature_C(p, Direction::heating, T_C, sigma_Pa);
  if (x <= p.A_s_C) return {xi_M, 0.0, 0.0};
  if (x >= p.A_f_C) return {0.0, 0.0, 0.0};
  const double a_A = kPi / (p.A_f_C - p.A_s_C);
  const double b_A = -a_A / p.C_A_Pa_per_K;
  const double phi = a_A * (T_C - p.A_s_C) + b_A * sigma_Pa;  // eq. (7)
  const double s = std::sin(phi);
  return {xi_M / 2.0 * (std::cos(phi) + 1.0), -xi_M / 2.0 * s * a_A, -xi_M / 2.0 * s * b_A};
}

BranchValue xi_cooling(const PlantParameters& p, double xi_A, double T_C, double sigma_Pa) {
  const double x = shifted_temperature_C(p, Direction::cooling, T_C, sigma_Pa);
  if (x <= p.M_f_C) return {1.0, 0.0, 0.0};
  if (x >= p.M_s_C) return {xi_A, 0.0, 0.0};
  const double a_M = kPi / (p.M_s_C - p.M_f_C);
  const double b_M = -a_M / p.C_M_Pa_per_K;
  const double phi = a_M * (T_C - p.M_f_C) + b_M * sigma_Pa;  // eq. (8)
  const double s = std::sin(phi);
  const double half = (1.0 - xi_A) / 2.0;
  return {half * std::cos(phi) + (1.0 + xi_A) / 2.0, -half * s * a_M, -half * s * b_M};
}

BranchValue martensite_fraction(const PlantParameters& p, const PhaseMemory& m, double T_C,
                                double sigma_Pa) {
  if (!m.following) return {m.xi_hold, 0.0, 0.0};
  return branch_value(p, m, T_C, sigma_Pa);
}

double activation_threshold_C(const PlantParameters& p, const PhaseMemory& m) {
  if (m.direction == Direction::heating) {
    // Solve ξ_M/2 (cos(a_A (x − A_s)) + 1) = ξ_hold for x in [A_s, A_f].
    if (m.xi_hold <= 0.0 || m.xi_M <= 0.0) return kInf;
    if (m.xi_hold >= m.xi_M) return p.A_s_C;
    const double c = std::clamp(2.0 * m.xi_hold / m.xi_M - 1.0, -1.0, 1.0);
    return p.A_s_C + std::acos(c) * (p.A_f_C - p.A_s_C) / kPi;
  }
  // Solve (1 − ξ_A)/2 cos(a_M (x − M_f)) + (1 + ξ_A)/2 = ξ_hold for x in [M_f, M_s].
  if (m.xi_hold >= 1.0 || m.xi_A >= 1.0) return -kInf;
  if (m.xi_hold <= m.xi_A) return p.M_s_C;
  const double c = std::clamp((2.0 * m.xi_hold - 1.0 - m.xi_A) / (1.0 - m.xi_A), -1.0, 1.0);
  return p.M_f_C + std::acos(c) * (p.M_s_C - p.M_f_C) / kPi;
}

double range_end_C(const PlantParameters& p, Direction d) {
  return d == Direction::heating ? p.A_f_C : p.M_f_C;
}

void reverse(PhaseMemory& m, Direction d, double xi_now) {
  if (d == m.direction) return;
  if (std::abs(xi_now - m.xi_phase_start) > kXiChangeTolerance) {
    // The phase that just ended moved ξ: the new branch is scaled from here.
    if (d == Direction::cooling) {
      m.xi_A = xi_now;
    } else {
      m.xi_M = xi_now;
    }
  }
  m.direction = d;
  m.following = false;
  m.catching_up = false;
  m.xi_hold = xi_now;
  m.xi_phase_start = xi_now;
}

BranchValue branch_value(const PlantParameters& p, const PhaseMemory& m, double T_C,
                         double sigma_Pa) {
  return m.direction == Direction::heating ? xi_heating(p, m.xi_M, T_C, sigma_Pa)
                                           : xi_cooling(p, m.xi_A, T_C, sigma_Pa);
}

void reconcile(const PlantParameters& p, PhaseMemory& m, double T_C, double sigma_Pa) {
  if (m.following || m.catching_up) return;
  const double x = shifted_temperature_C(p, m.direction, T_C, sigma_Pa);
  const double threshold = activation_threshold_C(p, m);
  const double tolerance = 1e-9 * std::max(1.0, std::abs(x));
  const bool past =
      m.direction == Direction::heating ? x > threshold + tolerance : x < threshold - tolerance;
  if (past) m.catching_up = true;
}

double catch_up_rate(const PlantParameters& p, const PhaseMemory& m, double xi, double T_C,
                     double sigma_Pa) {
  const double target = branch_value(p, m, T_C, sigma_Pa).xi;
  const double aim =
      m.direction == Direction::heating ? target - kCatchUpOvershoot : target + kCatchUpOvershoot;
  return (aim - xi) / kCatchUpTime_s;
}

QuasiStaticPhase::QuasiStaticPhase(const PlantParameters& p, double T0_C, PhaseMemory m)
    : p_(p),
      m_(m),
      T_prev_C_(T0_C),
      xi_(m.following ? martensite_fraction(p, m, T0_C, 0.0).xi : m.xi_hold) {}

double QuasiStaticPhase::step(double T_C, double sigma_Pa) {
  if (T_C != T_prev_C_) {
    reverse(m_, T_C > T_prev_C_ ? Direction::heating : Direction::cooling, xi_);
  }
  T_prev_C_ = T_C;
  const bool heating = m_.direction == Direction::heating;
  const double branch = heating ? xi_heating(p_, m_.xi_M, T_C, sigma_Pa).xi
                                : xi_cooling(p_, m_.xi_A, T_C, sigma_Pa).xi;
  // A branch takes over only while it asks for a smaller ξ (heating) or a larger ξ (cooling).
  const bool follows = heating ? branch < xi_ : branch > xi_;
  if (follows) xi_ = branch;
  m_.following = follows;
  m_.xi_hold = xi_;
  return xi_;
}

}  // namespace smarm
