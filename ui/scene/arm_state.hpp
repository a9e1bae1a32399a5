// What the 3D view shows of one instant: the arm's state, the compared and pinned arms, and
// the colours of the wire's temperature.
#pragma once

#include <QColor>
#include <QString>
#include <QStringList>
#include <limits>
#include <vector>

namespace smarm::ui {

/// Compare mode: another controller's arm, drawn translucent in its colour.
struct ComparedArm {
  double theta_deg = 0.0;
  QColor colour;
  QString label;  ///< The run's label in files (its CSV columns' group): "pid_2".
  QString name;   ///< What the readout calls it: "PID 2".
};

/// What the view shows of one instant.
struct ArmState {
  double theta_deg = 0.0;
  double theta_ref_deg = 0.0;  ///< NaN: no reference, no ghost.
  double temperature_C = 25.0;
  double stress_MPa = 0.0;
  double voltage_V = 0.0;
  double command_V = 0.0;  ///< What the controller asks; beyond a limit, a note says so.
  double t_s = 0.0;
  /// The colour bar's top, °C: at least 200, the run's peak rounded up (so that a 350 °C
  /// start-up is on the scale, not clipped).
  double bar_top_C = 200.0;
  double overlay_theta_deg = std::numeric_limits<double>::quiet_NaN();  ///< A pinned run's θ.
  /// Compare mode: the other controllers' arms, each a translucent link in its colour.
  std::vector<ComparedArm> compared{};
  QColor own_colour{};  ///< Compare mode: this run's colour and name in the readout.
  QString own_name{};
  /// Red banners of the window's own, above the view's warnings ("Rig stopped: no data for
  /// 200 ms; S sent").
  QStringList alerts{};
};

/// Ambient blue to hot red, for the wire and the colour bar.
QColor temperature_colour(double T_C, double cold_C, double hot_C);

}  // namespace smarm::ui
