// The phase model's invariants, checked on every sample of a run (docs/model.md §3.2):
// a wire that has been cooling for a while with its stress-shifted temperature below M_f is
// all martensite, and one that has been heating with it above A_f is all austenite,
// whatever the history that led there.
#pragma once

#include <gtest/gtest.h>

#include <span>

#include "core/model/parameters.hpp"
#include "core/sim/sample.hpp"

namespace smarm::testing {

/// How long T must have moved one way before the invariant applies, s: longer than any
/// branch reversal or catch-up takes, short against the thermal time constant (4 s).
inline constexpr double kSettledDirection_s = 0.2;
/// How far past the range end the shifted temperature must be, K.
inline constexpr double kPastRangeEnd_K = 0.5;

/// Returns how many samples the invariants applied to (so a test can see they were tested).
inline int expect_phase_invariants(const PlantParameters& p, std::span<const Sample> s,
                                   const std::string& what) {
  int applied = 0;
  std::size_t since_turn = 0;  // first sample of the current monotone run of T
  int direction = 0;
  for (std::size_t i = 1; i < s.size(); ++i) {
    const int d = s[i].temperature_C > s[i - 1].temperature_C   ? 1
                  : s[i].temperature_C < s[i - 1].temperature_C ? -1
                                                                : 0;
    if (d != direction) {
      direction = d;
      since_turn = i - 1;
    }
    if (d == 0 || s[i].t_s - s[since_turn].t_s < kSettledDirection_s) continue;
    const double sigma_Pa = s[i].stress_MPa * 1e6;
    if (d < 0) {
      const double x_M = s[i].temperature_C - sigma_Pa / p.C_M_Pa_per_K;
      if (x_M < p.M_f_C - kPastRangeEnd_K) {
        ++applied;
        if (s[i].martensite > 1.0 - 1e-6) continue;
        ADD_FAILURE() << what << ": cooling with T - sigma/C_M = " << x_M
                      << " °C below M_f, yet xi = " << s[i].martensite << " at t = " << s[i].t_s
                      << " s";
        return applied;
      }
    } else {
      const double x_A = s[i].temperature_C - sigma_Pa / p.C_A_Pa_per_K;
      if (x_A > p.A_f_C + kPastRangeEnd_K) {
        ++applied;
        if (s[i].martensite < 1e-6) continue;
        ADD_FAILURE() << what << ": heating with T - sigma/C_A = " << x_A
                      << " °C above A_f, yet xi = " << s[i].martensite << " at t = " << s[i].t_s
                      << " s";
        return applied;  // one message, not thousands
      }
    }
  }
  return applied;
}

}  // namespace smarm::testing
