// Summary figures of a run, over the samples with t ≥ from_s.
#pragma once

#include <span>

#include "core/sample.hpp"

namespace smarm {

struct RunMetrics {
  double from_s = 0.0;
  double rms_error_deg = 0.0;  ///< NaN without a reference.
  double max_error_deg = 0.0;  ///< Largest |θ_d − θ|; NaN without a reference.
  double peak_temperature_C = 0.0;
  double energy_J = 0.0;            ///< ∫ V²/R_wire dt over the window.
  double saturated_fraction = 0.0;  ///< Share of the window with the command beyond a limit.
  long samples = 0;                 ///< Samples in the window.
};

/// Throws std::invalid_argument when no sample lies in the window.
RunMetrics compute_metrics(std::span<const Sample> samples, double from_s);

}  // namespace smarm
