#include "core/model/plant.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/base/units.hpp"
#include "core/model/taut_balance.hpp"
#include "core/model/thermal.hpp"

namespace smarm {
namespace {

constexpr double kKelvin = units::kKelvinOffset;
// Two shifted temperatures this close count as equal when deciding whether the state sits
// at a branch's take-over point or past it. Either way ξ ends on the branch; what it decides
// is whether ξ first jumps by at most slope × tolerance ≈ 1e-7 (docs/model.md §3.3). The
// inverse cosine that gives a take-over point loses accuracy near the range ends, so this is
// well above rounding.
constexpr double kAtTakeOver_K = 1e-6;

int sign(double v) { return v > 0.0 ? 1 : v < 0.0 ? -1 : 0; }
int index(Switch s) { return static_cast<int>(s); }

}  // namespace

// The signs every discrete decision is made from. A function that has just crossed zero takes
// the sign it crossed to (its value at the located root may still be on the old side).
struct Plant::Signs {
  int drive_heating = 0;  ///< > 0: the wire is heating, by the branch rule.
  int drive_cooling = 0;  ///< > 0: the wire is cooling.
  int rate_A = 0;         ///< Sign of dx_A/dt with ξ held.
  int rate_M = 0;         ///< Sign of dx_M/dt with ξ held.
  int take_A = 0;         ///< Sign of x_A − (heating take-over), 0 at it.
  int take_M = 0;         ///< Sign of x_M − (cooling take-over), 0 at it.
  int end_A = 0;          ///< Sign of x_A − A_f.
  int end_M = 0;          ///< Sign of x_M − M_f.
};

Plant::Plant(const PlantParameters& p) : p_(p) { reset(); }

PlantState Plant::initial_state() const {
  // Hanging straight down, or resting on a stop when θ = 0 is outside them.
  PlantState x;
  x.T_C = p_.T_amb_C;
  x.theta_rad = std::clamp(0.0, p_.theta_min_rad, p_.theta_max_rad);
  return x;
}

void Plant::reset() {
  modes_ = {};  // holding ξ = 1, ξ_M = 1, ξ_A = 0
  // At σ = 0 a cold wire carries no load until heating drives the stress up.
  modes_.slack = true;
}

double Plant::latent_heat_J(double sigma_Pa) const {
  // Eq. (6): ΔH(σ) = ΔH T°(σ)/T°, in kelvin, times the wire's volume.
  const double T0_K = 0.5 * (p_.M_s_C + p_.A_s_C) + kKelvin;
  const double T0_sigma_K =
      0.5 * (p_.M_s_C + sigma_Pa / p_.C_M_Pa_per_K + p_.A_s_C + sigma_Pa / p_.C_A_Pa_per_K) +
      kKelvin;
  return p_.latent_heat_J_per_m3 * T0_sigma_K / T0_K * p_.wire_area_m2 * p_.wire_length_m;
}

double Plant::martensite_fraction(const PlantState& x) const {
  return smarm::martensite_fraction(p_, modes_.phase, x.T_C, x.sigma_Pa).xi;
}

PlantRates Plant::rates(const PlantState& x, double voltage_V) const {
  return rates_in(modes_, x, voltage_V);
}

PlantRates Plant::rates_in(const PlantModes& m, const PlantState& x, double voltage_V) const {
  PlantRates r;
  const BranchValue br = smarm::martensite_fraction(p_, m.phase, x.T_C, x.sigma_Pa);
  r.xi = br.xi;
  const double mc = p_.wire_mass_kg() * p_.c_p_J_per_kgK;
  const double q = net_heating_power_W(p_, voltage_V, x.T_C);  // eq. (1)
  const double L = p_.latent_heat ? latent_heat_J(m.slack ? 0.0 : x.sigma_Pa) : 0.0;
  const double eps_rate = -p_.coupler_radius_m * x.omega_rad_s / p_.wire_length_m;  // eq. (11)
  const double E = br.xi * p_.E_M_Pa + (1.0 - br.xi) * p_.E_A_Pa;                   // eq. (10)
  const double Omega = -E * p_.eps_L;
  const double Theta = p_.Theta_Pa_per_K;
  if (!m.phase.following) {
    r.dT_C_per_s = q / mc;
    r.dsigma_Pa_per_s = m.slack ? 0.0 : E * eps_rate + Theta * r.dT_C_per_s;  // eq. (9), ξ held
  } else if (m.slack) {
    // σ held at 0: m c dT/dt = q + L ∂ξ/∂T dT/dt.
    r.dT_C_per_s = q / (mc - L * br.dxi_dT);
  } else {
    // The heat balance with latent heat, eq. (9) and dξ/dt = ∂ξ/∂T dT/dt + ∂ξ/∂σ dσ/dt, solved
    // together for dT/dt and dσ/dt (docs/model.md §3.4).
    const TautBalance t = taut_balance(mc, L, Omega, Theta, E, eps_rate, br);
    r.dT_C_per_s = (q * t.a22 - t.a12 * t.b2) / t.det;
    r.dsigma_Pa_per_s = (t.a11 * t.b2 - t.a21 * q) / t.det;
  }
  r.dxi_per_s = br.dxi_dT * r.dT_C_per_s + br.dxi_dsigma * r.dsigma_Pa_per_s;
  r.latent_W = L * r.dxi_per_s;

  r.wire_torque_Nm = p_.wire_area_m2 * std::max(x.sigma_Pa, 0.0) * p_.coupler_radius_m;  // eq. (13)
  if (m.contact == Contact::lower) {
    const double push = p_.stop_stiffness_Nm_per_rad * (p_.theta_min_rad - x.theta_rad) -
                        p_.stop_damping_Nms_per_rad * x.omega_rad_s;
    r.stop_torque_Nm = std::max(push, 0.0);  // a stop pushes, never pulls
  } else if (m.contact == Contact::upper) {
    const double push = p_.stop_stiffness_Nm_per_rad * (x.theta_rad - p_.theta_max_rad) +
                        p_.stop_damping_Nms_per_rad * x.omega_rad_s;
    r.stop_torque_Nm = -std::max(push, 0.0);
  }
  const double gravity_Nm =
      p_.link_mass_kg * p_.gravity_m_per_s2 * 0.5 * p_.link_length_m * std::sin(x.theta_rad);
  r.dtheta_rad_per_s = x.omega_rad_s;
  r.domega_rad_per_s2 =
      (r.wire_torque_Nm - p_.k_s_Nm_per_rad * x.theta_rad -
       (p_.b_s_Nms_per_rad + p_.c_Nms_per_rad) * x.omega_rad_s - gravity_Nm + r.stop_torque_Nm) /
      p_.inertia_kgm2();  // eq. (12)
  return r;
}

std::pair<double, double> Plant::held_rates(const PlantState& x, double voltage_V) const {
  PlantModes held = modes_;
  held.phase.following = false;
  held.phase.xi = martensite_fraction(x);
  const PlantRates r = rates_in(held, x, voltage_V);
  return {r.dT_C_per_s, r.dsigma_Pa_per_s};
}

Plant::Level Plant::branch_rate(Direction d, const PlantState& x, double voltage_V) const {
  const auto [dT, dsigma] = held_rates(x, voltage_V);
  const double C = d == Direction::heating ? p_.C_A_Pa_per_K : p_.C_M_Pa_per_K;
  // dx/dt with ξ held: the same sign as with ξ moving (docs/model.md §3.2).
  return {dT - dsigma / C, std::abs(dT) + std::abs(dsigma) / C};
}

Plant::Level Plant::drive(Direction d, const PlantState& x, double voltage_V) const {
  const double s = d == Direction::heating ? 1.0 : -1.0;
  if (p_.branch_rule == BranchRule::temperature) {
    // The paper's dT/dt, with ξ held: the net heat input of eq. (1). (With latent heat on,
    // the latent term is left out so that the decision does not depend on itself.)
    const double heat = voltage_V * voltage_V / p_.wire_resistance_ohm();
    const double q = net_heating_power_W(p_, voltage_V, x.T_C);
    return {s * q, heat + std::abs(heat - q)};
  }
  // The stress-shifted temperature: heating while x_A rises, cooling while x_M falls.
  const Level rate = branch_rate(d, x, voltage_V);
  return {s * rate.value, rate.scale};
}

double Plant::level(Switch sw, const Level& l) const {
  return l.value +
         modes_.last_crossing[static_cast<std::size_t>(index(sw))] * switch_hysteresis_ * l.scale;
}

Plant::Signs Plant::signs(const PlantState& x, double voltage_V,
                          std::span<const int> crossed) const {
  auto pick = [&](Switch s, double value) {
    const int c = crossed.empty() ? 0 : crossed[static_cast<std::size_t>(index(s))];
    return c != 0 ? c : sign(value);
  };
  const PhaseMemory& ph = modes_.phase;
  const double x_A = shifted_temperature_C(p_, Direction::heating, x.T_C, x.sigma_Pa);
  const double x_M = shifted_temperature_C(p_, Direction::cooling, x.T_C, x.sigma_Pa);
  auto near = [](double d) { return std::abs(d) <= kAtTakeOver_K ? 0.0 : d; };
  Signs s;
  auto picked = [&](Switch sw, const Level& l) { return pick(sw, level(sw, l)); };
  s.drive_heating = picked(Switch::heating_drive, drive(Direction::heating, x, voltage_V));
  s.drive_cooling = picked(Switch::cooling_drive, drive(Direction::cooling, x, voltage_V));
  s.rate_A = picked(Switch::heating_rate, branch_rate(Direction::heating, x, voltage_V));
  s.rate_M = picked(Switch::cooling_rate, branch_rate(Direction::cooling, x, voltage_V));
  const double t_A = take_over_C(p_, ph, Direction::heating);
  const double t_M = take_over_C(p_, ph, Direction::cooling);
  s.take_A = std::isfinite(t_A) ? pick(Switch::heating_take_over, near(x_A - t_A)) : -1;
  s.take_M = std::isfinite(t_M) ? pick(Switch::cooling_take_over, near(x_M - t_M)) : 1;
  s.end_A = pick(Switch::heating_end, x_A - p_.A_f_C);
  s.end_M = pick(Switch::cooling_end, x_M - p_.M_f_C);
  return s;
}

void Plant::settle_phase(PlantState& x, double voltage_V, std::span<const int> crossed) {
  PhaseMemory& ph = modes_.phase;
  modes_.held_back_heating = modes_.held_back_cooling = false;
  // A few rounds at most: a release, then a jump, then following from the jump's end. The
  // crossings hold until a jump moves the state (after it, every sign is read afresh).
  for (int round = 0; round < 4; ++round) {
    const Signs s = signs(x, voltage_V, crossed);
    if (ph.following) {
      const bool heating = ph.branch == Direction::heating;
      const bool driven = heating ? s.drive_heating > 0 : s.drive_cooling > 0;
      const bool into = heating ? s.rate_A > 0 : s.rate_M < 0;
      const bool at_end = heating ? s.end_A >= 0 : s.end_M <= 0;
      if (driven && into && !at_end) {
        modes_.pending_heating = modes_.pending_cooling = false;
        return;
      }
      // Released: ξ holds where the branch left it (exactly at the range's end there).
      const double xi_now = at_end ? (heating ? 0.0 : 1.0) : martensite_fraction(x);
      ph.hold(xi_now);
      x.xi = xi_now;
      continue;  // hold: may the other branch act? (with this round's crossings forgotten)
    }
    const bool reached_heating = s.take_A > 0 || (s.take_A == 0 && s.rate_A > 0);
    const bool reached_cooling = s.take_M < 0 || (s.take_M == 0 && s.rate_M < 0);
    bool jumped = false;
    for (const Direction d : {Direction::heating, Direction::cooling}) {
      const bool heating = d == Direction::heating;
      const bool acts =
          heating ? reached_heating && s.drive_heating > 0 : reached_cooling && s.drive_cooling > 0;
      if (!acts) continue;
      if (!(heating ? s.take_A > 0 : s.take_M < 0)) {  // at its take-over point: follow
        ph.start(d);
        ph.following = true;
        x.xi = martensite_fraction(x);
        modes_.pending_heating = modes_.pending_cooling = false;
        return;
      }
      const Landing l = landing(d, x);
      if (held_back(d, l, crossed)) {
        (heating ? modes_.held_back_heating : modes_.held_back_cooling) = true;
        continue;  // ξ holds; the other branch may still act (under the stress rule)
      }
      jump(d, l, x);  // then on the branch, at its take-over point: follow if it moves on
      crossed = {};
      jumped = true;
      break;
    }
    if (jumped) {
      modes_.held_back_heating = modes_.held_back_cooling = false;
      continue;
    }
    modes_.pending_heating = reached_heating;
    modes_.pending_cooling = reached_cooling;
    x.xi = ph.xi;
    return;
  }
  x.xi = martensite_fraction(x);
}

double Plant::take_over_point(Direction d) const {
  // A pure function of the phase memory (its scale for d and its held ξ), which changes only
  // at events: the switching functions ask for it at every evaluation, an acos each.
  const PhaseMemory& ph = modes_.phase;
  TakeOverMemo& memo = take_over_memo_[d == Direction::heating ? 0 : 1];
  const double scale = ph.scale(d);
  if (!(memo.scale == scale && memo.xi == ph.xi)) {
    memo = {scale, ph.xi, take_over_C(p_, d, scale, ph.xi)};
  }
  return memo.point_C;
}

Plant::Landing Plant::landing(Direction d, const PlantState& x) const {
  // ξ moves at once to ξ⁺ = branch(T⁺, σ⁺), along the instant's path at fixed ε: dσ = Ω(ξ) dξ
  // + Θ dT (eq. 9), and, with latent heat, m c_p dT = ΔH(σ) V_w dξ (docs/model.md §3.3).
  const PhaseMemory& ph = modes_.phase;
  const double scale = ph.scale(d);
  const double xi0 = ph.xi;
  const double mc = p_.wire_mass_kg() * p_.c_p_J_per_kgK;
  const bool slack = modes_.slack;
  struct Point {
    double T, sigma, latent;
  };
  // The path from ξ0 to ξ1, by RK4 in ξ.
  auto path = [&](double xi1) {
    Point pt{x.T_C, x.sigma_Pa, 0.0};
    auto slope = [&](double xi, const Point& at) {
      const double L = p_.latent_heat ? latent_heat_J(at.sigma) : 0.0;
      const double dT = L / mc;
      const double E = xi * p_.E_M_Pa + (1.0 - xi) * p_.E_A_Pa;
      double ds = -E * p_.eps_L + p_.Theta_Pa_per_K * dT;
      if (slack || (at.sigma <= 0.0 && ds * (xi1 - xi0) < 0.0)) ds = 0.0;  // a wire cannot push
      return Point{dT, ds, L};
    };
    constexpr int kSteps = 16;
    const double h = (xi1 - xi0) / kSteps;
    for (int i = 0; i < kSteps; ++i) {
      const double xi = xi0 + h * i;
      auto add = [](const Point& a, const Point& k, double f) {
        return Point{a.T + f * k.T, a.sigma + f * k.sigma, a.latent + f * k.latent};
      };
      const Point k1 = slope(xi, pt);
      const Point k2 = slope(xi + h / 2, add(pt, k1, h / 2));
      const Point k3 = slope(xi + h / 2, add(pt, k2, h / 2));
      const Point k4 = slope(xi + h, add(pt, k3, h));
      pt = Point{
          pt.T + h / 6 * (k1.T + 2 * k2.T + 2 * k3.T + k4.T),
          std::max(0.0, pt.sigma + h / 6 * (k1.sigma + 2 * k2.sigma + 2 * k3.sigma + k4.sigma)),
          pt.latent + h / 6 * (k1.latent + 2 * k2.latent + 2 * k3.latent + k4.latent)};
    }
    return pt;
  };
  // G(ξ1) = branch(path(ξ1)) − ξ1 changes sign once between ξ0 and the branch's far end, and
  // decreases strictly in ξ1 (where it does not change sign, the jump goes to the end G's sign
  // points to). Its root to 10⁻¹⁵ by false position with the Illinois rule (the end kept twice
  // in a row has its value halved), which keeps the bracket and converges superlinearly: about
  // 13 paths where bisection took 50, each 64 slopes. Where two trials have not halved the
  // bracket the next is its midpoint, so it halves at least every third trial, as bisection's
  // does every one.
  auto G = [&](double xi1) {
    const Point pt = path(xi1);
    return branch_value(p_, d, scale, pt.T, pt.sigma).xi - xi1;
  };
  double lo = d == Direction::heating ? 0.0 : xi0;
  double hi = d == Direction::heating ? xi0 : 1.0;
  constexpr double kWidth = 1e-15;
  if (hi - lo > kWidth) {
    double g_lo = G(lo), g_hi = G(hi);
    if (g_lo <= 0.0) {
      hi = lo;
    } else if (g_hi > 0.0) {
      lo = hi;
    } else {
      int kept = 0;                 // −1: lo was replaced last, +1: hi was
      double checkpoint = hi - lo;  // the bracket two trials ago
      for (int i = 0; i < 180 && hi - lo > kWidth; ++i) {
        double next = (lo * g_hi - hi * g_lo) / (g_hi - g_lo);
        bool bisect = !(next > lo && next < hi);
        if (i > 0 && i % 2 == 0) {
          bisect = bisect || hi - lo > 0.5 * checkpoint;
          checkpoint = hi - lo;
        }
        if (bisect) next = 0.5 * (lo + hi);
        const double g = G(next);
        if (g > 0.0) {
          lo = next, g_lo = g;
          if (kept == -1) g_hi *= 0.5;
          kept = -1;
        } else {
          hi = next, g_hi = g;
          if (kept == 1) g_lo *= 0.5;
          kept = 1;
        }
      }
    }
  }
  const double xi1 = 0.5 * (lo + hi);
  const Point end = path(xi1);
  return {xi1, end.T, end.sigma, p_.latent_heat ? end.latent : 0.0};
}

double Plant::landing_past_K(Direction d, const Landing& l) const {
  // After the jump, the other branch's scale is reset to ξ⁺ (it did not move ξ last): its
  // take-over point is the start of its range, M_s or A_s, unless ξ⁺ is at its end.
  PhaseMemory after = modes_.phase;
  after.start(d);
  after.hold(l.xi);
  const Direction other = d == Direction::heating ? Direction::cooling : Direction::heating;
  const double t = take_over_C(p_, after, other);
  if (!std::isfinite(t)) return -1.0;  // the other branch can never act on it
  const double x = shifted_temperature_C(p_, other, l.T_C, l.sigma_Pa);
  return d == Direction::heating ? t - x : x - t;
}

bool Plant::held_back(Direction d, const Landing& l, std::span<const int> crossed) const {
  // A branch that moved ξ last goes on along its own curve, as if it had been followed: the
  // rule is for a jump that starts a phase (its scale reset), the one a turn can undo.
  if (modes_.phase.last_moved == d) return false;
  const Switch sw = d == Direction::heating ? Switch::heating_landing : Switch::cooling_landing;
  const int c = crossed.empty() ? 0 : crossed[static_cast<std::size_t>(index(sw))];
  if (c != 0) return c > 0;
  // Within the take-over tolerance the landing counts as at the other branch's take-over
  // point, where the wire's next turn follows that branch on from it: no jump back.
  return landing_past_K(d, l) > kAtTakeOver_K;
}

void Plant::jump(Direction d, const Landing& l, PlantState& x) {
  PhaseMemory& ph = modes_.phase;
  ph.start(d);
  x.T_C = l.T_C;
  x.sigma_Pa = l.sigma_Pa;
  x.latent_J += l.latent_J;
  x.xi = l.xi;
  ph.hold(l.xi);
}

void Plant::settle_slack(PlantState& x, double voltage_V, int crossed) {
  if (crossed < 0 && !modes_.slack) {
    modes_.slack = true;
    x.sigma_Pa = 0.0;
    return;
  }
  if (crossed > 0 && modes_.slack) {
    modes_.slack = false;
    return;
  }
  if (crossed != 0) return;
  if (x.sigma_Pa > 0.0) {
    modes_.slack = false;
    return;
  }
  PlantModes taut = modes_;
  taut.slack = false;
  const PlantRates r = rates_in(taut, x, voltage_V);
  double rate = r.dsigma_Pa_per_s;
  if (rate == 0.0) {
    // Exactly at rest (an arm resting on a stop, an unpowered wire at ambient): the stress
    // rate starts from zero the way the strain rate does, ε̈ = −r ω̇ / l0 (eq. 11). An arm
    // settling into a stop stretches the wire from its first instant; read as slack, the
    // wire let it sink and then flipped between slack and taut on the rounding of ω
    // (docs/model.md §3.4).
    rate = -r.domega_rad_per_s2;
  }
  modes_.slack = rate <= 0.0;
  x.sigma_Pa = 0.0;
}

void Plant::settle_contact(const PlantState& x, double voltage_V, int lower_crossed,
                           int upper_crossed) {
  if (lower_crossed < 0) {
    modes_.contact = Contact::lower;
  } else if (lower_crossed > 0 && modes_.contact == Contact::lower) {
    modes_.contact = Contact::none;
  }
  if (upper_crossed > 0) {
    modes_.contact = Contact::upper;
  } else if (upper_crossed < 0 && modes_.contact == Contact::upper) {
    modes_.contact = Contact::none;
  }
  if (lower_crossed != 0 || upper_crossed != 0) return;
  if (x.theta_rad < p_.theta_min_rad) {
    modes_.contact = Contact::lower;
  } else if (x.theta_rad > p_.theta_max_rad) {
    modes_.contact = Contact::upper;
  } else if (x.theta_rad > p_.theta_min_rad && x.theta_rad < p_.theta_max_rad) {
    modes_.contact = Contact::none;
  } else {
    // On a stop exactly (at rest on it at the start): in contact if the arm presses into it.
    PlantModes free = modes_;
    free.contact = Contact::none;
    const double acc = rates_in(free, x, voltage_V).domega_rad_per_s2;
    const bool at_lower = x.theta_rad == p_.theta_min_rad;
    const double into = (x.omega_rad_s != 0.0 ? x.omega_rad_s : acc) * (at_lower ? -1.0 : 1.0);
    modes_.contact = into > 0.0 ? (at_lower ? Contact::lower : Contact::upper) : Contact::none;
  }
}

GrazingGaps Plant::grazing_gaps(const PlantState& x, double voltage_V) const {
  GrazingGaps g;
  const PhaseMemory& ph = modes_.phase;
  auto relative = [](const Level& l) { return l.scale > 0.0 ? l.value / l.scale : l.value; };
  const bool heating = ph.following ? ph.branch == Direction::heating : modes_.pending_heating;
  const bool cooling = ph.following ? ph.branch == Direction::cooling : modes_.pending_cooling;
  if (heating) g.heating_drive = relative(drive(Direction::heating, x, voltage_V));
  if (cooling) g.cooling_drive = relative(drive(Direction::cooling, x, voltage_V));
  if (!ph.following) {
    const double t_A = take_over_point(Direction::heating);
    const double t_M = take_over_point(Direction::cooling);
    if (std::isfinite(t_A) && !modes_.pending_heating) {
      g.heating_take_over_K =
          shifted_temperature_C(p_, Direction::heating, x.T_C, x.sigma_Pa) - t_A;
    }
    if (std::isfinite(t_M) && !modes_.pending_cooling) {
      g.cooling_take_over_K =
          shifted_temperature_C(p_, Direction::cooling, x.T_C, x.sigma_Pa) - t_M;
    }
  }
  return g;
}

void Plant::switching_functions(const PlantState& x, double voltage_V, std::span<double> g) const {
  std::fill(g.begin(), g.end(), 1.0);  // a function that does not apply never crosses
  const PhaseMemory& ph = modes_.phase;
  const double x_A = shifted_temperature_C(p_, Direction::heating, x.T_C, x.sigma_Pa);
  const double x_M = shifted_temperature_C(p_, Direction::cooling, x.T_C, x.sigma_Pa);
  auto set = [&](Switch s, double v) { g[static_cast<std::size_t>(index(s))] = v; };
  auto set_level = [&](Switch sw, const Level& l) { set(sw, level(sw, l)); };
  if (ph.following && ph.branch == Direction::heating) {
    set_level(Switch::heating_drive, drive(Direction::heating, x, voltage_V));
    set_level(Switch::heating_rate, branch_rate(Direction::heating, x, voltage_V));
    set(Switch::heating_end, x_A - p_.A_f_C);
  } else if (ph.following) {
    set_level(Switch::cooling_drive, drive(Direction::cooling, x, voltage_V));
    set_level(Switch::cooling_rate, branch_rate(Direction::cooling, x, voltage_V));
    set(Switch::cooling_end, x_M - p_.M_f_C);
  } else {
    // Holding: only the take-over points matter, and the drive of a branch that is past its
    // take-over point. Where nothing can transform, no reversal of dT/dt is an event.
    const double t_A = take_over_point(Direction::heating);
    const double t_M = take_over_point(Direction::cooling);
    if (std::isfinite(t_A)) set(Switch::heating_take_over, x_A - t_A);
    if (std::isfinite(t_M)) set(Switch::cooling_take_over, x_M - t_M);
    if (modes_.pending_heating)
      set_level(Switch::heating_drive, drive(Direction::heating, x, voltage_V));
    if (modes_.pending_cooling)
      set_level(Switch::cooling_drive, drive(Direction::cooling, x, voltage_V));
    // A jump held back waits for its landing to come out of the other branch's range.
    for (const Direction d : {Direction::heating, Direction::cooling}) {
      const bool heating = d == Direction::heating;
      if (!(heating ? modes_.held_back_heating : modes_.held_back_cooling)) continue;
      set(heating ? Switch::heating_landing : Switch::cooling_landing,
          landing_past_K(d, landing(d, x)));
    }
  }
  if (modes_.slack) {
    PlantModes taut = modes_;
    taut.slack = false;
    set(Switch::slack, rates_in(taut, x, voltage_V).dsigma_Pa_per_s * 1e-6);  // MPa/s
  } else {
    set(Switch::slack, x.sigma_Pa * 1e-6);  // MPa
  }
  set(Switch::lower_stop, x.theta_rad - p_.theta_min_rad);
  set(Switch::upper_stop, x.theta_rad - p_.theta_max_rad);
}

void Plant::side_exact_zeros(const PlantState& x, double voltage_V, std::span<double> g) const {
  if (modes_.phase.following) return;
  // A release leaves ξ exactly at the take-over point of the branch that moved it. Where x
  // then moves slower than its own rounding (a wire parked at a stationary temperature under
  // an arm at rest), x − x* is exactly 0 for a while, and CVODE takes an exact zero for a
  // root: it found one a rounding unit of t after each restart. A zero that x is moving
  // away from, back to the side the modes were decided for, is on that side; one it moves
  // through is left alone (docs/model.md §6).
  auto side = [&](Switch sw, Direction d, int decided) {
    double& v = g[static_cast<std::size_t>(index(sw))];
    if (v != 0.0 || sign(branch_rate(d, x, voltage_V).value) != decided) return;
    v = decided * std::numeric_limits<double>::min();
  };
  side(Switch::heating_take_over, Direction::heating, modes_.pending_heating ? 1 : -1);
  side(Switch::cooling_take_over, Direction::cooling, modes_.pending_cooling ? -1 : 1);
}

void Plant::on_events(std::span<const int> crossed, PlantState& x, double voltage_V) {
  auto c = [&](Switch s) { return crossed[static_cast<std::size_t>(index(s))]; };
  for (int i = 0; i < kNumSwitches; ++i) {
    if (crossed[static_cast<std::size_t>(i)] == 0) continue;
    switch (static_cast<Switch>(i)) {
      case Switch::slack:
        settle_slack(x, voltage_V, c(Switch::slack));
        break;
      case Switch::lower_stop:
      case Switch::upper_stop:
        settle_contact(x, voltage_V, c(Switch::lower_stop), c(Switch::upper_stop));
        break;
      case Switch::heating_drive:
      case Switch::cooling_drive:
      case Switch::heating_rate:
      case Switch::cooling_rate:
      case Switch::heating_take_over:
      case Switch::cooling_take_over:
      case Switch::heating_end:
      case Switch::cooling_end:
      case Switch::heating_landing:
      case Switch::cooling_landing:
        break;  // the phase is settled below, from all its crossings at once
    }
  }
  // A drive or a rate that crossed must cross back by switch_hysteresis_ of its terms before
  // that counts: at rounding level it is noise (docs/model.md §6, "Noise at zero").
  for (Switch sw :
       {Switch::heating_drive, Switch::cooling_drive, Switch::heating_rate, Switch::cooling_rate}) {
    if (c(sw) != 0) modes_.last_crossing[static_cast<std::size_t>(index(sw))] = c(sw);
  }
  const double sigma_before = x.sigma_Pa;
  settle_phase(x, voltage_V, crossed);
  if (x.sigma_Pa != sigma_before) settle_slack(x, voltage_V, 0);  // a jump moved σ
}

void Plant::settle_modes(PlantState& x, double voltage_V) {
  settle_contact(x, voltage_V, 0, 0);
  // Phase and slack depend on each other through dσ/dt; two rounds reach a fixed point.
  for (int round = 0; round < 2; ++round) {
    settle_slack(x, voltage_V, 0);
    settle_phase(x, voltage_V, {});
  }
}

void Plant::set_parameters(const PlantParameters& p, PlantState& x, double voltage_V) {
  const double xi_now = martensite_fraction(x);
  p_ = p;
  take_over_memo_ = {};
  modes_.phase.hold(xi_now);  // then the new parameters' branches decide from here
  settle_modes(x, voltage_V);
}

}  // namespace smarm
