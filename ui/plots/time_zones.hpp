// The time plots' zones: the time spans with the command beyond a voltage limit, the wire
// hotter than its safe temperature, or more stressed than its safe stress, shaded on the time
// plots whose spec asks for them (Decoration::saturation_zones, hot_zones, stress_zones).
#pragma once

#include <cstddef>
#include <vector>

#include "core/control/controller_settings.hpp"
#include "core/model/safety_limits.hpp"
#include "core/sim/sample_view.hpp"

class QwtPlot;
class QwtPlotZoneItem;

namespace smarm::ui {

class TimeZones {
 public:
  /// On `plots`, the time plots of time_plot_specs() in order (they own the zones drawn).
  explicit TimeZones(std::vector<QwtPlot*> plots);

  /// Shades every span of consecutive samples among [i0, i1) of `samples` that lies beyond the
  /// limits `g` (the command, V) or `safety` (the temperature, °C; the stress, MPa), from its
  /// first sample's time to its last's (or to sample i1 − 1's), and hides the zones left over.
  /// i0 == i1 hides them all.
  void update(const SampleView& samples, std::size_t i0, std::size_t i1, const ActuatorSettings& g,
              const SafetyLimits& safety);

 private:
  struct Zones {  // per time plot, reused from one update to the next
    std::vector<QwtPlotZoneItem*> saturation;
    std::vector<QwtPlotZoneItem*> hot;
    std::vector<QwtPlotZoneItem*> stress;
  };
  std::vector<QwtPlot*> plots_;
  std::vector<Zones> zones_;
};

}  // namespace smarm::ui
