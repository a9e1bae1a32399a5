// The hysteresis loops of a whole run, for figures (docs/model.md §8, "Figures"): θ against
// V and ξ against T over every cycle (shaded from light to dark, first cycle to last, which
// the θ–V plot's legend numbers "cycle 1" … when there are several), with
// arrows that show the direction of travel, the transformation temperatures marked on ξ–T
// (shifted by the stress the wire carried while it transformed, heating and cooling apart),
// each axis ranged to the data.
#pragma once

#include <QString>
#include <memory>
#include <vector>

#include "core/scenario/scenario.hpp"
#include "core/sim/sample.hpp"

class QwtPlot;

namespace smarm::ui {

class HysteresisFigure {
 public:
  /// `plot_w_px` × `plot_h_px` is about the size each plot is drawn at: the arrows are
  /// shaped for it.
  HysteresisFigure(const std::vector<Sample>& samples, const Scenario& scenario, int plot_w_px,
                   int plot_h_px);
  ~HysteresisFigure();
  HysteresisFigure(const HysteresisFigure&) = delete;
  HysteresisFigure& operator=(const HysteresisFigure&) = delete;

  QwtPlot* theta_voltage() const { return plots_[0].get(); }
  QwtPlot* xi_temperature() const { return plots_[1].get(); }
  /// The stresses the transformation temperatures are shifted by: the medians while the
  /// wire transformed heating (A_s, A_f) and cooling (M_s, M_f), MPa.
  double stress_heating_MPa() const { return stress_heating_MPa_; }
  double stress_cooling_MPa() const { return stress_cooling_MPa_; }
  /// How many cycles the run has (by the period of its voltage program or reference).
  int cycles() const { return cycles_; }

 private:
  std::unique_ptr<QwtPlot> plots_[2];
  double stress_heating_MPa_ = 0.0;
  double stress_cooling_MPa_ = 0.0;
  int cycles_ = 1;
};

}  // namespace smarm::ui
