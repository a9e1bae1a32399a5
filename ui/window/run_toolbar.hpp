// The window's toolbar: Run or Pause, Step, Reset and Record; the speed; the plots' time
// window, Whole run and Follow live; Reset view of the 3D view.
#pragma once

#include <QToolBar>

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QSlider;

namespace smarm::ui {

class ArmView;
class PlotPanel;

/// A speed factor as the toolbar and the status bar show it: "0.1×", "1×", "2.5×", "100×".
QString speed_text(double factor);

class RunToolbar : public QToolBar {
  Q_OBJECT

 public:
  /// What Step advances while paused, s.
  static constexpr double kStep_s = 0.1;

  /// Shows `record` (the recording's own action) after Reset, and sets the time window,
  /// whole run and scrolling of `plots` and the view of `arm` itself.
  RunToolbar(QAction* record, PlotPanel* plots, ArmView* arm, QWidget* parent = nullptr);

  QAction* run() const { return run_; }
  QAction* step() const { return step_; }
  QAction* reset() const { return reset_; }
  /// Checked while the plots scroll with the run (a zoom or a pan unchecks it).
  QAction* follow_live() const { return live_; }
  QAction* reset_view() const { return reset_view_; }

  /// Shows the simulation running or paused: Run's check, text and icon; Step only while
  /// paused.
  void show_running(bool running);
  /// The speed set, simulated seconds per real second: one of 0.1, 0.2, 0.5, 1, 2, 5, 10, 20,
  /// 50, 100 (the slider's positions).
  double speed() const;
  /// Sets the slider to the position nearest `factor` (on a log scale).
  void set_speed(double factor);
  /// The plots' time window, s (5 … 3600).
  void set_plot_window(double seconds);

 signals:
  /// Run or Pause pressed (or its shortcut).
  void running_toggled(bool running);
  /// Step pressed: advance dt_s if paused.
  void step_requested(double dt_s);
  void reset_requested();
  /// The speed slider moved.
  void speed_changed(double factor);

 private:
  QAction* run_ = nullptr;
  QAction* step_ = nullptr;
  QAction* reset_ = nullptr;
  QAction* live_ = nullptr;
  QAction* reset_view_ = nullptr;
  QSlider* speed_ = nullptr;
  QLabel* speed_label_ = nullptr;
  QDoubleSpinBox* window_s_ = nullptr;
  QCheckBox* whole_run_ = nullptr;
};

}  // namespace smarm::ui
