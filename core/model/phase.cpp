#include "core/model/phase.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace smarm {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

double stress_shift_K(const PlantParameters& p, Direction d, double sigma_Pa) {
  return sigma_Pa / (d == Direction::heating ? p.C_A_Pa_per_K : p.C_M_Pa_per_K);
}

double shifted_temperature_C(const PlantParameters& p, Direction d, double T_C, double sigma_Pa) {
  return T_C - stress_shift_K(p, d, sigma_Pa);
}

BranchValue xi_heating(const PlantParameters& p, double xi_M, double T_C, double sigma_Pa) {
  const double x = shifted_temperature_C(p, Direction::heating, T_C, sigma_Pa);
  if (x <= p.A_s_C) return {xi_M, 0.0, 0.0};
  if (x >= p.A_f_C) return {0.0, 0.0, 0.0};
  const double a_A = kPi / (p.A_f_C - p.A_s_C);
  const double b_A = -a_A / p.C_A_Pa_per_K;
  const double phi = a_A * (T_C - p.A_s_C) + b_A * sigma_Pa;  // eq. (7)
  const double s = std::sin(phi);
  const double c = std::cos(phi);
  const double half = xi_M / 2.0;
  // ∂²ξ/∂v∂w = −ξ_M/2 cos φ · ∂φ/∂v ∂φ/∂w (docs/model.md §3.8).
  return {half * (c + 1.0),      -half * s * a_A,       -half * s * b_A,
          -half * c * a_A * a_A, -half * c * a_A * b_A, -half * c * b_A * b_A};
}

BranchValue xi_cooling(const PlantParameters& p, double xi_A, double T_C, double sigma_Pa) {
  const double x = shifted_temperature_C(p, Direction::cooling, T_C, sigma_Pa);
  if (x <= p.M_f_C) return {1.0, 0.0, 0.0};
  if (x >= p.M_s_C) return {xi_A, 0.0, 0.0};
  const double a_M = kPi / (p.M_s_C - p.M_f_C);
  const double b_M = -a_M / p.C_M_Pa_per_K;
  const double phi = a_M * (T_C - p.M_f_C) + b_M * sigma_Pa;  // eq. (8)
  const double s = std::sin(phi);
  const double c = std::cos(phi);
  const double half = (1.0 - xi_A) / 2.0;
  return {half * c + (1.0 + xi_A) / 2.0, -half * s * a_M,       -half * s * b_M,
          -half * c * a_M * a_M,         -half * c * a_M * b_M, -half * c * b_M * b_M};
}

BranchValue branch_value(const PlantParameters& p, Direction d, double scale, double T_C,
                         double sigma_Pa) {
  return d == Direction::heating ? xi_heating(p, scale, T_C, sigma_Pa)
                                 : xi_cooling(p, scale, T_C, sigma_Pa);
}

double take_over_C(const PlantParameters& p, Direction d, double scale, double xi) {
  if (d == Direction::heating) {
    // Solve ξ_M/2 (cos(a_A (x − A_s)) + 1) = ξ for x in [A_s, A_f].
    if (xi <= 0.0 || scale <= 0.0) return kInf;
    if (xi >= scale) return p.A_s_C;
    const double c = std::clamp(2.0 * xi / scale - 1.0, -1.0, 1.0);
    return p.A_s_C + std::acos(c) * (p.A_f_C - p.A_s_C) / kPi;
  }
  // Solve (1 − ξ_A)/2 cos(a_M (x − M_f)) + (1 + ξ_A)/2 = ξ for x in [M_f, M_s].
  if (xi >= 1.0 || scale >= 1.0) return -kInf;
  if (xi <= scale) return p.M_s_C;
  const double c = std::clamp((2.0 * xi - 1.0 - scale) / (1.0 - scale), -1.0, 1.0);
  return p.M_f_C + std::acos(c) * (p.M_s_C - p.M_f_C) / kPi;
}

double range_end_C(const PlantParameters& p, Direction d) {
  return d == Direction::heating ? p.A_f_C : p.M_f_C;
}

double PhaseMemory::scale(Direction d) const {
  if (last_moved == d) return d == Direction::heating ? xi_M : xi_A;
  return xi;  // the other branch moved ξ last (or none did): this one starts from here
}

void PhaseMemory::start(Direction d) {
  const double s = scale(d);
  (d == Direction::heating ? xi_M : xi_A) = s;
  last_moved = d;
  branch = d;
}

void PhaseMemory::hold(double xi_now) {
  following = false;
  xi = xi_now;
}

BranchValue martensite_fraction(const PlantParameters& p, const PhaseMemory& m, double T_C,
                                double sigma_Pa) {
  if (!m.following) return {m.xi, 0.0, 0.0};
  return branch_value(p, m.branch, m.branch == Direction::heating ? m.xi_M : m.xi_A, T_C, sigma_Pa);
}

double take_over_C(const PlantParameters& p, const PhaseMemory& m, Direction d) {
  return take_over_C(p, d, m.scale(d), m.xi);
}

QuasiStaticPhase::QuasiStaticPhase(const PlantParameters& p, double T0_C, PhaseMemory m)
    : p_(p), m_(m), T_prev_C_(T0_C) {
  m_.following = false;
}

double QuasiStaticPhase::step(double T_C, double sigma_Pa) {
  if (T_C != T_prev_C_) {
    const Direction d = T_C > T_prev_C_ ? Direction::heating : Direction::cooling;
    const double b = branch_value(p_, d, m_.scale(d), T_C, sigma_Pa).xi;
    // A branch acts only while it asks for a smaller ξ (heating) or a larger ξ (cooling).
    if (d == Direction::heating ? b < m_.xi : b > m_.xi) {
      m_.start(d);
      m_.xi = b;
    }
  }
  T_prev_C_ = T_C;
  return m_.xi;
}

}  // namespace smarm
