// The history row under the plots: a slider through the run so far (the 3D view shows the
// arm then, the plots mark the time), Back to live, and Play while a log is replayed.
#pragma once

#include <QWidget>
#include <optional>

#include "core/sim/run_history.hpp"

class QLabel;
class QPushButton;
class QSlider;

namespace smarm::ui {

class HistoryScrubber : public QWidget {
  Q_OBJECT

 public:
  /// Scrubs through `history` (which must outlive it) as it is at each moment.
  explicit HistoryScrubber(const RunHistory& history, QWidget* parent = nullptr);

  /// Shows the cursor on the history (nothing: live); Back to live is offered when
  /// `can_go_live`. Nothing changes while the slider is held.
  void show_cursor(std::optional<double> cursor_s, bool can_go_live);
  /// Play is there only while a log is replayed (not playing once it goes).
  void set_replaying(bool on);
  /// Play's state: "❚❚ Pause" while playing, "▶ Play" otherwise (without signalling it).
  void show_playing(bool playing);

 signals:
  /// The slider was dragged to t_s.
  void scrubbed(double t_s);
  /// Back to live was pressed.
  void live_requested();
  /// Play or Pause was pressed.
  void play_toggled(bool playing);

 private:
  static constexpr int kSteps = 10000;  ///< Slider positions over the history's span.

  const RunHistory& history_;
  QPushButton* play_;
  QSlider* slider_;
  QLabel* label_;
  QPushButton* live_;
};

}  // namespace smarm::ui
