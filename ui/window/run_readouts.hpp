// The status bar's readouts of the run: the simulated time, the speed achieved and asked,
// the solver's steps, and how smoothly the window animates it.
#pragma once

#include <QElapsedTimer>

#include "ui/session/simulation_worker.hpp"

class QLabel;
class QStatusBar;

namespace smarm::ui {

class RunReadouts {
 public:
  /// Adds the readouts to `bar`, at its right.
  explicit RunReadouts(QStatusBar* bar);

  /// The worker's latest status.
  void show(const WorkerStatus& status);
  /// A frame was drawn. Once a second the frame rate is measured again, and shown while
  /// the run is `running` (paused, the window only redraws).
  void frame_drawn(bool running);
  /// Shows or hides the simulation's readouts (hidden while a rig's run is shown: its own
  /// status line says what the rig does).
  void set_shown(bool shown);
  /// Frames drawn per second, as last measured.
  double frames_per_second() const { return fps_; }

 private:
  QLabel* time_;
  QLabel* factor_;
  QLabel* steps_;
  QLabel* fps_label_;
  QElapsedTimer clock_;
  int frames_ = 0;
  double fps_ = 0.0;
};

}  // namespace smarm::ui
