// Summary figures of a run, over the samples with t ≥ from_s, as one table: the text and
// JSON summaries of `smarm run` and the columns of a sweep all follow kMetrics, in order.
// A new metric is a member of RunMetrics, a row of kMetrics, and its lines in
// MetricsAccumulator (or, for the solver's figures, where the run is made).
#pragma once

#include <array>
#include <span>
#include <string_view>

#include "core/sim/sample.hpp"

namespace smarm {

struct RunMetrics {
  double from_s = 0.0;
  double rms_error_deg = 0.0;  ///< NaN without a reference.
  double max_error_deg = 0.0;  ///< Largest |θ_d − θ|; NaN without a reference.
  double peak_temperature_C = 0.0;
  double energy_J = 0.0;  ///< ∫ V²/R_wire dt over the window.
  double peak_stress_MPa = 0.0;
  double saturated_fraction = 0.0;  ///< Share of the window with the command beyond a limit.
  double saturated_time_s = 0.0;    ///< Time in the window with the command beyond a limit.
  double voltage_reversals = 0.0;   ///< Turns of the applied voltage by more than 10 mV.
  // For a step reference (θ_d takes two values, one jump), measured from the jump:
  double overshoot_deg = 0.0;    ///< Furthest θ went past the final θ_d; NaN if no step.
  double rise_time_s = 0.0;      ///< From 10 % to 90 % of the step; NaN if no step or never.
  double settling_time_s = 0.0;  ///< After the jump, until |e| ≤ 2° for good; NaN if never.
  double solver_steps = 0.0;     ///< CVODE's internal steps over the whole run.
  double solver_events = 0.0;    ///< Mode changes handled over the whole run.
  double wall_time_ms = 0.0;     ///< Wall-clock time the run took.
  long samples = 0;              ///< Samples in the window.
};

/// One summary figure: its name (JSON key, sweep column), unit, the label tables show, how
/// it is computed, where it lives, whether it is a count, whether it is reproducible, and
/// whether the window's Compare tab shows it. Every table of metrics reads this list: a new
/// row here reaches the text and JSON summaries, a sweep's columns and quantiles, `smarm
/// compare` and the Compare tab.
struct MetricInfo {
  std::string_view name;
  std::string_view unit;
  std::string_view label;  ///< As a teacher names it in a table: "RMS error".
  int decimals = 2;        ///< Shown in a table (the tooltip and the files have every digit).
  std::string_view description;
  double RunMetrics::*member = nullptr;
  bool whole_number = false;
  /// The same bits every time the run is made (not the wall time): a sweep's CSV has only
  /// these, so that a rerun, or shards merged, give the same file.
  bool reproducible = true;
  /// A row of the window's Compare tab (the solver's counters and a share that repeats a
  /// time are not).
  bool compared = true;
  /// A figure of the model, whose spread --verify reports and judges (core/study/verify.hpp);
  /// the solver's work and the wall time are not: they differ under any perturbation.
  bool verified = true;
};

inline constexpr auto kMetrics = std::to_array<MetricInfo>({
    {.name = "rms_error_deg",
     .unit = "deg",
     .label = "RMS error",
     .description = "RMS of θ_d − θ over the samples in the window",
     .member = &RunMetrics::rms_error_deg},
    {.name = "max_error_deg",
     .unit = "deg",
     .label = "Peak error",
     .description = "largest |θ_d − θ| over the samples in the window",
     .member = &RunMetrics::max_error_deg},
    {.name = "peak_temperature_C",
     .unit = "°C",
     .label = "Peak T",
     .decimals = 1,
     .description = "highest wire temperature sampled in the window",
     .member = &RunMetrics::peak_temperature_C},
    {.name = "energy_J",
     .unit = "J",
     .label = "Energy",
     .decimals = 1,
     .description = "∫ V²/R_wire dt over the window (from the integrated state, exact)",
     .member = &RunMetrics::energy_J},
    {.name = "saturated_fraction",
     .unit = "",
     .label = "Saturated share",
     .description = "share of the window with the command beyond a voltage limit",
     .member = &RunMetrics::saturated_fraction,
     .compared = false},
    {.name = "peak_stress_MPa",
     .unit = "MPa",
     .label = "Peak σ",
     .decimals = 0,
     .description = "highest wire stress sampled in the window",
     .member = &RunMetrics::peak_stress_MPa},
    {.name = "saturated_time_s",
     .unit = "s",
     .label = "Saturated",
     .decimals = 1,
     .description = "time in the window with the command beyond a voltage limit",
     .member = &RunMetrics::saturated_time_s},
    {.name = "voltage_reversals",
     .unit = "",
     .label = "V reversals",
     .decimals = 0,
     .description = "turns of the applied voltage in the window, each a move of more than 10 mV "
                    "against the last one (chattering)",
     .member = &RunMetrics::voltage_reversals,
     .whole_number = true},
    {.name = "overshoot_deg",
     .unit = "deg",
     .label = "Overshoot",
     .description =
         "step reference: how far θ went past the final θ_d after the jump (nan without a step)",
     .member = &RunMetrics::overshoot_deg},
    {.name = "rise_time_s",
     .unit = "s",
     .label = "Rise time",
     .description = "step reference: from 10 % to 90 % of the step (nan without one)",
     .member = &RunMetrics::rise_time_s},
    {.name = "settling_time_s",
     .unit = "s",
     .label = "Settling (2°)",
     .description = "step reference: from the jump until |θ_d − θ| stays within 2° to the end "
                    "(nan if it does not)",
     .member = &RunMetrics::settling_time_s},
    {.name = "solver_steps",
     .unit = "",
     .label = "Solver steps",
     .decimals = 0,
     .description = "CVODE's internal steps over the whole run",
     .member = &RunMetrics::solver_steps,
     .whole_number = true,
     .compared = false,
     .verified = false},
    {.name = "solver_events",
     .unit = "",
     .label = "Solver events",
     .decimals = 0,
     .description = "mode changes (root events) over the whole run",
     .member = &RunMetrics::solver_events,
     .whole_number = true,
     .compared = false,
     .verified = false},
    {.name = "wall_time_ms",
     .unit = "ms",
     .label = "Wall time",
     .decimals = 0,
     .description = "wall-clock time of the run",
     .member = &RunMetrics::wall_time_ms,
     .reproducible = false,
     .compared = false,
     .verified = false},
});

/// The band a step's settling time is measured to, deg.
inline constexpr double kSettlingBand_deg = 2.0;
/// The smallest move of the applied voltage that counts for a reversal, V.
inline constexpr double kReversalThreshold_V = 0.01;

/// The figures computed from the samples, online: a sample at a time, in time order, in
/// constant memory (a run of any length streams through it). The same figures as
/// compute_metrics(), which is this over a span.
class MetricsAccumulator {
 public:
  explicit MetricsAccumulator(double from_s);
  void add(const Sample& s);
  /// The figures so far (not the solver's or the wall time's). Throws std::invalid_argument
  /// when no sample lies in the window.
  RunMetrics result() const;
  long samples_seen() const { return seen_; }

 private:
  double from_s_;
  long seen_ = 0;
  RunMetrics m_;
  double sum_sq_ = 0.0;
  double max_abs_ = 0.0;
  double peak_T_;
  bool any_in_window_ = false;
  Sample first_;  ///< The first sample, and the last.
  Sample last_;
  // The cumulative columns (energy, saturated time) where the window opens, interpolated
  // between the samples either side of from_s.
  double energy_at_from_ = 0.0;
  double saturated_at_from_ = 0.0;
  // Reversals of the applied voltage.
  long reversals_ = 0;
  int direction_ = 0;
  double extreme_ = 0.0;
  // A step of θ_d: its one jump (a second change means no step).
  bool jumped_ = false;
  bool not_a_step_ = false;
  double r0_ = 0.0, r1_ = 0.0, t_jump_ = 0.0;
  double past_ = 0.0, t10_, t90_;
  bool ever_outside_ = false, outside_now_ = false;
  double settled_at_ = 0.0;  ///< The first sample after the last one outside the band.
};

/// The figures computed from the samples (not the solver's or the wall time's). Throws
/// std::invalid_argument when no sample lies in the window.
RunMetrics compute_metrics(std::span<const Sample> samples, double from_s);

}  // namespace smarm
