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
  return m.direction == Direction::heating ? xi_heating(p, m.xi_M, T_C, sigma_Pa)
                                           : xi_cooling(p, m.xi_A, T_C, sigma_Pa);
}

double activation_threshold_C(const PlantParameters& p, const PhaseMemory& m) {
  if (m.blocked) return m.direction == Direction::heating ? kInf : -kInf;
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
  m.blocked = false;
  m.xi_hold = xi_now;
  m.xi_phase_start = xi_now;
}

void reconcile(const PlantParameters& p, PhaseMemory& m, double T_C, double sigma_Pa) {
  if (m.following || m.blocked) return;
  const double x = shifted_temperature_C(p, m.direction, T_C, sigma_Pa);
  const double threshold = activation_threshold_C(p, m);
  if (m.direction == Direction::heating) {
    if (!(x > threshold)) return;
    // ξ_h = ξ_M · shape(x), shape from 1 at A_s to 0 at A_f.
    const double shape = xi_heating(p, 1.0, T_C, sigma_Pa).xi;
    if (shape > 1e-9) {
      m.xi_M = m.xi_hold / shape;
    } else {
      m.blocked = true;
    }
  } else {
    if (!(x < threshold)) return;
    // ξ_c = w + ξ_A (1 − w), w from 0 at M_s to 1 at M_f.
    const double w = xi_cooling(p, 0.0, T_C, sigma_Pa).xi;
    if (w < 1.0 - 1e-9) {
      m.xi_A = (m.xi_hold - w) / (1.0 - w);
    } else {
      m.blocked = true;
    }
  }
}

QuasiStaticPhase::QuasiStaticPhase(const PlantParameters& p, double T0_C, PhaseMemory m)
    : p_(p), m_(m), T_prev_C_(T0_C), xi_(m.following ? martensite_fraction(p, m, T0_C, 0.0).xi
                                                     : m.xi_hold) {}

double QuasiStaticPhase::step(double T_C, double sigma_Pa) {
  if (T_C != T_prev_C_) {
    const Direction d = T_C > T_prev_C_ ? Direction::heating : Direction::cooling;
    if (d != m_.direction) {
      reverse(m_, d, xi_);
      reconcile(p_, m_, T_prev_C_, sigma_prev_Pa_);  // at the turning point
    }
  }
  T_prev_C_ = T_C;
  sigma_prev_Pa_ = sigma_Pa;
  const bool heating = m_.direction == Direction::heating;
  const double branch = heating ? xi_heating(p_, m_.xi_M, T_C, sigma_Pa).xi
                                : xi_cooling(p_, m_.xi_A, T_C, sigma_Pa).xi;
  // A branch takes over only while it asks for a smaller ξ (heating) or a larger ξ (cooling).
  const bool follows = !m_.blocked && (heating ? branch < xi_ : branch > xi_);
  if (follows) xi_ = branch;
  m_.following = follows;
  m_.xi_hold = xi_;
  return xi_;
}

}  // namespace smarm
