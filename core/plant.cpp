#include "core/plant.hpp"

#include <algorithm>
#include <cmath>

#include "core/thermal.hpp"

namespace smarm {
namespace {

bool transforming_direction(Direction d, double shifted_rate) {
  // Heating lowers ξ as the shifted temperature rises; cooling raises it as it falls.
  return d == Direction::heating ? shifted_rate > 0.0 : shifted_rate < 0.0;
}

}  // namespace

Plant::Plant(const PlantParameters& p) : p_(p) { reset(); }

PlantState Plant::initial_state() const {
  // Hanging straight down, or resting on a stop when θ = 0 is outside them.
  const double theta0 = std::clamp(0.0, p_.theta_min_rad, p_.theta_max_rad);
  return {p_.T_amb_C, 0.0, theta0, 0.0, 1.0};
}

void Plant::reset() {
  modes_ = {};
  modes_.phase = PhaseMemory{};  // heating, holding ξ = 1, ξ_M = 1, ξ_A = 0
  // At σ = 0 a cold wire carries no load until heating drives the stress up.
  modes_.slack = true;
}

double Plant::martensite_fraction(const PlantState& x) const {
  if (modes_.phase.catching_up) return x.xi;
  return smarm::martensite_fraction(p_, modes_.phase, x.T_C, x.sigma_Pa).xi;
}

void Plant::sync(PlantState& x) const {
  if (!modes_.phase.catching_up) x.xi = martensite_fraction(x);
}

PlantRates Plant::rates(const PlantState& x, double voltage_V) const {
  return rates_in(modes_, x, voltage_V);
}

PlantRates Plant::rates_in(const PlantModes& m, const PlantState& x, double voltage_V) const {
  PlantRates r;
  BranchValue br = smarm::martensite_fraction(p_, m.phase, x.T_C, x.sigma_Pa);
  if (m.phase.catching_up) br = {x.xi, 0.0, 0.0};
  r.xi = br.xi;
  r.c_p_eff_J_per_kgK = effective_specific_heat_J_per_kgK(p_, m.phase, x.T_C, x.sigma_Pa);
  r.dT_C_per_s = net_heating_power_W(p_, voltage_V, x.T_C) /
                 (p_.wire_mass_kg() * r.c_p_eff_J_per_kgK);  // eq. (1)/(3)

  const double eps_rate = -p_.coupler_radius_m * x.omega_rad_s / p_.wire_length_m;  // eq. (11)
  const double E = br.xi * p_.E_M_Pa + (1.0 - br.xi) * p_.E_A_Pa;                   // eq. (10)
  const double Omega = -E * p_.eps_L;
  if (m.phase.catching_up) {
    // ξ relaxes on its own; eq. (9) is then explicit in dξ/dt.
    r.dxi_per_s = catch_up_rate(p_, m.phase, x.xi, x.T_C, x.sigma_Pa);
    if (!m.slack) {
      r.dsigma_Pa_per_s = E * eps_rate + Omega * r.dxi_per_s + p_.Theta_Pa_per_K * r.dT_C_per_s;
    }
  } else {
    if (!m.slack) {
      // Eq. (9) with dξ/dt = ∂ξ/∂T dT/dt + ∂ξ/∂σ dσ/dt, solved for dσ/dt.
      r.dsigma_Pa_per_s = (E * eps_rate + (Omega * br.dxi_dT + p_.Theta_Pa_per_K) * r.dT_C_per_s) /
                          (1.0 - Omega * br.dxi_dsigma);
    }
    r.dxi_per_s = br.dxi_dT * r.dT_C_per_s + br.dxi_dsigma * r.dsigma_Pa_per_s;
  }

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

double Plant::shifted_rate(const PlantModes& m, const PlantState& x, double voltage_V) const {
  const PlantRates r = rates_in(m, x, voltage_V);
  const double C = m.phase.direction == Direction::heating ? p_.C_A_Pa_per_K : p_.C_M_Pa_per_K;
  return r.dT_C_per_s - r.dsigma_Pa_per_s / C;
}

void Plant::switching_functions(const PlantState& x, double voltage_V, std::span<double> g) const {
  const PhaseMemory& ph = modes_.phase;
  const bool heating = ph.direction == Direction::heating;
  const double shifted = shifted_temperature_C(p_, ph.direction, x.T_C, x.sigma_Pa);
  g[0] = net_heating_power_W(p_, voltage_V, x.T_C);
  if (ph.catching_up) {
    g[1] = x.xi - branch_value(p_, ph, x.T_C, x.sigma_Pa).xi;
    g[2] = 1.0;
  } else if (ph.following) {
    g[1] = shifted_rate(modes_, x, voltage_V);
    g[2] = shifted - range_end_C(p_, ph.direction);
  } else {
    const double threshold = activation_threshold_C(p_, ph);
    g[1] = std::isfinite(threshold) ? shifted - threshold : 1.0;
    g[2] = 1.0;
  }
  g[3] = !modes_.reversal_pending ? 1.0
         : heating                ? x.T_C - (modes_.turn_T_C - kReversalHysteresis_K)
                                  : x.T_C - (modes_.turn_T_C + kReversalHysteresis_K);
  if (modes_.slack) {
    PlantModes taut = modes_;
    taut.slack = false;
    g[4] = rates_in(taut, x, voltage_V).dsigma_Pa_per_s * 1e-6;  // MPa/s
  } else {
    g[4] = x.sigma_Pa * 1e-6;  // MPa
  }
  g[5] = x.theta_rad - p_.theta_min_rad;
  g[6] = x.theta_rad - p_.theta_max_rad;
}

void Plant::note_turning(double q_W, double T_C) {
  const bool heating = modes_.phase.direction == Direction::heating;
  const bool against = heating ? q_W < 0.0 : q_W > 0.0;
  const bool along = heating ? q_W > 0.0 : q_W < 0.0;
  if (against) {
    // The turning point is the extreme temperature of the phase so far, even if a brief
    // return along the direction went unnoticed.
    const bool further = heating ? T_C > modes_.turn_T_C : T_C < modes_.turn_T_C;
    if (!modes_.reversal_pending || further) modes_.turn_T_C = T_C;
    modes_.reversal_pending = true;
  } else if (along) {
    modes_.reversal_pending = false;
  }
}

void Plant::stop_following(const PlantState& x) {
  PhaseMemory& ph = modes_.phase;
  ph.xi_hold = smarm::martensite_fraction(p_, ph, x.T_C, x.sigma_Pa).xi;
  ph.following = false;
}

void Plant::on_switch(int index, int direction, PlantState& x, double voltage_V) {
  PhaseMemory& ph = modes_.phase;
  const bool heating = ph.direction == Direction::heating;
  switch (index) {
    case 0:  // dT/dt changed sign: a reversal becomes pending, or is called off
      note_turning(direction > 0 ? 1.0 : -1.0, x.T_C);
      break;
    case 1:
      if (ph.catching_up) {
        if (heating ? direction < 0 : direction > 0) {  // ξ has met its branch
          ph.catching_up = false;
          ph.following = true;
        }
      } else if (ph.following) {
        if (heating ? direction < 0 : direction > 0) stop_following(x);
      } else if (heating ? direction > 0 : direction < 0) {
        ph.following = true;
      }
      break;
    case 2:  // a corner of ξ(T, σ), nothing to switch
      break;
    case 3:
      if (modes_.reversal_pending && (heating ? direction < 0 : direction > 0)) {
        modes_.reversal_pending = false;
        reverse(ph, heating ? Direction::cooling : Direction::heating, martensite_fraction(x));
        settle_phase(x, voltage_V);
      }
      break;
    case 4:
      if (!modes_.slack && direction < 0) {
        modes_.slack = true;
        x.sigma_Pa = 0.0;
      } else if (modes_.slack && direction > 0) {
        modes_.slack = false;
      }
      break;
    case 5:
      if (direction < 0) {
        modes_.contact = Contact::lower;
      } else if (modes_.contact == Contact::lower) {
        modes_.contact = Contact::none;
      }
      break;
    case 6:
      if (direction > 0) {
        modes_.contact = Contact::upper;
      } else if (modes_.contact == Contact::upper) {
        modes_.contact = Contact::none;
      }
      break;
    default:
      break;
  }
  sync(x);
}

void Plant::settle_phase(PlantState& x, double voltage_V) {
  PhaseMemory& ph = modes_.phase;
  if (ph.catching_up) return;
  if (ph.following) {
    if (!transforming_direction(ph.direction, shifted_rate(modes_, x, voltage_V))) {
      stop_following(x);
    }
    return;
  }
  reconcile(p_, ph, x.T_C, x.sigma_Pa);
  if (ph.catching_up) {
    x.xi = ph.xi_hold;
    return;
  }
  const double threshold = activation_threshold_C(p_, ph);
  if (!std::isfinite(threshold)) return;
  const double shifted = shifted_temperature_C(p_, ph.direction, x.T_C, x.sigma_Pa);
  const double tolerance = 1e-9 * std::max(1.0, std::abs(threshold));
  const bool reached = ph.direction == Direction::heating ? shifted >= threshold - tolerance
                                                          : shifted <= threshold + tolerance;
  if (!reached) return;
  PlantModes trial = modes_;
  trial.phase.following = true;
  if (transforming_direction(ph.direction, shifted_rate(trial, x, voltage_V))) {
    ph.following = true;
  }
}

void Plant::settle_slack(PlantState& x, double voltage_V) {
  if (x.sigma_Pa > 0.0) {
    modes_.slack = false;
    return;
  }
  PlantModes taut = modes_;
  taut.slack = false;
  modes_.slack = rates_in(taut, x, voltage_V).dsigma_Pa_per_s <= 0.0;
  x.sigma_Pa = 0.0;
}

void Plant::settle_modes(PlantState& x, double voltage_V) {
  note_turning(net_heating_power_W(p_, voltage_V, x.T_C), x.T_C);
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
    const PlantRates r = rates_in(free, x, voltage_V);
    const bool at_lower = x.theta_rad == p_.theta_min_rad;
    const double into = at_lower ? -(x.omega_rad_s != 0.0 ? x.omega_rad_s : r.domega_rad_per_s2)
                                 : (x.omega_rad_s != 0.0 ? x.omega_rad_s : r.domega_rad_per_s2);
    modes_.contact = into > 0.0 ? (at_lower ? Contact::lower : Contact::upper) : Contact::none;
  }
  // Phase and slack depend on each other through dσ/dt; two rounds reach a fixed point.
  for (int round = 0; round < 2; ++round) {
    settle_slack(x, voltage_V);
    settle_phase(x, voltage_V);
  }
  sync(x);
}

void Plant::set_parameters(const PlantParameters& p, const PlantState& x, double voltage_V) {
  const double xi_now = martensite_fraction(x);
  p_ = p;
  PhaseMemory& ph = modes_.phase;
  ph.following = false;
  ph.xi_hold = xi_now;  // settle_modes() reconciles the branch with the new temperatures
  PlantState projected = x;
  settle_modes(projected, voltage_V);
}

}  // namespace smarm
