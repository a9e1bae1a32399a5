#include "core/model/model_equations.hpp"

namespace smarm {
namespace {

EquationGroup heat_transfer(const PlantParameters& p) {
  return {"Heat transfer",
          "§3.1, eq. 1–6",
          {
              {"(1)",
               "m c_p dT/dt = V²/R_wire − h(T) A_w (T − T_amb) + L(σ) dξ/dt",
               {"m", "c_p", "T", "V", "R_wire", "h(T)", "A_w", "T_amb", "L(σ)", "ξ"},
               p.latent_heat ? "latent heat on: L(σ) dξ/dt releases heat while ξ rises"
                             : "latent heat off: L = 0, the paper's eq. (1)"},
              {"(2)", "h(T) = h0 + h2 T²", {"h(T)", "h0", "h2", "T"}, "T in °C"},
              {"",
               "R_wire = R l0,   m = m_w l0,   V_w = A l0",
               {"R_wire", "R", "l0", "m", "m_w", "V_w", "A"},
               "the whole wire is one lump"},
              {"(6)",
               "L(σ) = ΔH(σ) V_w,   ΔH(σ) = ΔH T°(σ)/T°",
               {"L(σ)", "ΔH(σ)", "V_w", "ΔH", "T°(σ)", "T°"},
               ""},
              {"(6)",
               "T° = (M_s + A_s)/2,   T°(σ) = (M_s + σ/C_M + A_s + σ/C_A)/2",
               {"T°", "M_s", "A_s", "T°(σ)", "σ", "C_M", "C_A"},
               "in kelvin for the ratio"},
              {"",
               "P_el = V²/R_wire,   P_conv = h(T) A_w (T − T_amb)",
               {"P_el", "V", "R_wire", "P_conv", "h(T)", "A_w", "T", "T_amb"},
               "the power in and the convection out"},
          }};
}

EquationGroup phase(const PlantParameters& p) {
  std::vector<Equation> eqs = {
      {"",
       "x_A = T − σ/C_A,   x_M = T − σ/C_M",
       {"x_A", "x_M", "T", "σ", "C_A", "C_M"},
       "the branches depend on T and σ only through these"},
      {"(7)",
       "heating:  ξ = ξ_M/2 · {cos[a_A (T − A_s) + b_A σ] + 1}",
       {"ξ", "ξ_M", "a_A", "T", "A_s", "b_A", "σ"},
       "for A_s ≤ x_A ≤ A_f; ξ_M below, 0 above"},
      {"", "a_A = π/(A_f − A_s),   b_A = −a_A/C_A", {"a_A", "A_f", "A_s", "b_A", "C_A"}, ""},
      {"(8)",
       "cooling:  ξ = (1 − ξ_A)/2 · cos[a_M (T − M_f) + b_M σ] + (1 + ξ_A)/2",
       {"ξ", "ξ_A", "a_M", "T", "M_f", "b_M", "σ"},
       "for M_f ≤ x_M ≤ M_s; 1 below, ξ_A above"},
      {"", "a_M = π/(M_s − M_f),   b_M = −a_M/C_M", {"a_M", "M_s", "M_f", "b_M", "C_M"}, ""},
      {"",
       "A_s(σ) = A_s + σ/C_A,   A_f(σ) = A_f + σ/C_A",
       {"A_s(σ)", "A_s", "σ", "C_A", "A_f(σ)", "A_f"},
       ""},
      {"",
       "M_s(σ) = M_s + σ/C_M,   M_f(σ) = M_f + σ/C_M",
       {"M_s(σ)", "M_s", "σ", "C_M", "M_f(σ)", "M_f"},
       "the ranges in T at this stress"},
      {"",
       "heating take-over:  x*_A = A_s + acos(2 ξ_h/ξ_M − 1)/a_A",
       {"x*_A", "A_s", "ξ_h", "ξ_M", "a_A"},
       "while ξ holds at ξ_h, heating follows once x_A reaches x*_A"},
      {"",
       "cooling take-over:  x*_M = M_f + acos((2 ξ_h − 1 − ξ_A)/(1 − ξ_A))/a_M",
       {"x*_M", "M_f", "ξ_h", "ξ_A", "a_M"},
       "while ξ holds at ξ_h, cooling follows once x_M falls to x*_M"},
  };
  if (p.branch_rule == BranchRule::temperature) {
    eqs.push_back({"",
                   "heating while P_el − P_conv > 0,   cooling while P_el − P_conv < 0",
                   {"P_el", "P_conv"},
                   "the branch rule temperature (the paper's): the sign of dT/dt with ξ held"});
  } else {
    eqs.push_back({"",
                   "heating while dx_A/dt > 0,   cooling while dx_M/dt < 0",
                   {"dx_A/dt", "dx_M/dt"},
                   "the branch rule shifted_temperature: the rates with ξ held"});
    eqs.push_back({"",
                   "dx_A/dt = dT/dt − (dσ/dt)/C_A,   dx_M/dt = dT/dt − (dσ/dt)/C_M",
                   {"dx_A/dt", "dT/dt", "C_A", "dx_M/dt", "C_M"},
                   "dT/dt = (P_el − P_conv)/(m c_p) and dσ/dt of eq. (9), both with ξ held"});
  }
  eqs.push_back({"",
                 "ξ_M := ξ when heating starts to move ξ after cooling did (ξ_A likewise)",
                 {"ξ_M", "ξ", "ξ_A"},
                 "the branch memory: a branch follows while the wire moves its way and it asks "
                 "for a smaller (heating) or larger (cooling) ξ; else ξ holds"});
  return {"Phase transformation", "§3.2, eq. 7–8", std::move(eqs)};
}

EquationGroup constitutive() {
  return {"Constitutive model",
          "§3.4, eq. 9–10",
          {
              {"(9)",
               "dσ/dt = E(ξ) dε/dt + Ω(ξ) dξ/dt + Θ dT/dt",
               {"σ", "E(ξ)", "dε/dt", "Ω(ξ)", "ξ", "Θ", "T"},
               "a slack wire (σ = 0 falling) holds σ = 0 until the taut rate turns positive"},
              {"(10)",
               "E(ξ) = ξ E_M + (1 − ξ) E_A,   Ω(ξ) = −E(ξ) ε_L",
               {"E(ξ)", "ξ", "E_M", "E_A", "Ω(ξ)", "ε_L"},
               ""},
          }};
}

EquationGroup dynamics() {
  return {"Kinematics and dynamics",
          "§3.5, eq. 11–13",
          {
              {"(11)", "dε/dt = −r ω / l0", {"dε/dt", "r", "ω", "l0"}, ""},
              {"(12)",
               "J dω/dt = τ_w − k_s θ − (b_s + c) ω − m_link g (L/2) sin θ + τ_stop",
               {"J", "ω", "τ_w", "k_s", "θ", "b_s", "c", "m_link", "g", "L", "τ_stop"},
               ""},
              {"(13)", "τ_w = A σ r", {"τ_w", "A", "σ", "r"}, "a wire cannot push: 0 for σ ≤ 0"},
              {"", "J = m_link L²/3", {"J", "m_link", "L"}, "a thin rod about its end"},
          }};
}

EquationGroup end_stops() {
  return {"End stops",
          "§3.6",
          {
              {"",
               "τ_stop = max(0, k_stop (θ_min − θ) − b_stop ω)",
               {"τ_stop", "k_stop", "θ_min", "θ", "b_stop", "ω"},
               "in contact below θ_min"},
              {"",
               "τ_stop = −max(0, k_stop (θ − θ_max) + b_stop ω)",
               {"τ_stop", "k_stop", "θ", "θ_max", "b_stop", "ω"},
               "in contact above θ_max; 0 between the stops"},
          }};
}

}  // namespace

std::vector<EquationGroup> plant_equations(const PlantParameters& p) {
  return {heat_transfer(p), phase(p), constitutive(), dynamics(), end_stops()};
}

}  // namespace smarm
