#include "ui/window/run_toolbar.hpp"

#include <QAction>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <QStyle>
#include <algorithm>
#include <cmath>

#include "ui/plots/plot_panel.hpp"
#include "ui/scene/arm_view.hpp"
#include "ui/window/menu_table.hpp"

namespace smarm::ui {
namespace {

// The slider's positions are these speeds, so that 1× (and every other) is exact.
constexpr double kSpeeds[] = {0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0};
constexpr int kLastSpeed = static_cast<int>(std::size(kSpeeds)) - 1;

double speed_of(int pos) { return kSpeeds[std::clamp(pos, 0, kLastSpeed)]; }

// The position of the speed nearest `speed` on a log scale.
int pos_of(double speed) {
  int best = 0;
  for (int i = 1; i <= kLastSpeed; ++i) {
    if (std::abs(std::log(kSpeeds[i] / speed)) < std::abs(std::log(kSpeeds[best] / speed)))
      best = i;
  }
  return best;
}

}  // namespace

QString speed_text(double s) {
  // The shortest text that shows the factor exactly as set: "0.1×", "1×", "2.5×", "100×".
  return QString("%1×").arg(QString::number(s, 'g', 3));
}

RunToolbar::RunToolbar(QAction* record, PlotPanel* plots, ArmView* arm, QWidget* parent)
    : QToolBar("Run", parent) {
  setObjectName("run");
  setMovable(false);
  setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  run_ = make_action(this, {.text = "Run",
                            .shortcut = Qt::Key_Space,
                            .tip = "Run or pause the simulation (Space)",
                            .icon = style()->standardIcon(QStyle::SP_MediaPlay),
                            .toggled = [this](bool on) { emit running_toggled(on); }});
  step_ = make_action(this, {.text = "Step",
                             .shortcut = Qt::Key_S,
                             .tip = QString("Advance %1 s while paused (S)").arg(kStep_s),
                             .icon = style()->standardIcon(QStyle::SP_MediaSeekForward),
                             .triggered = [this] { emit step_requested(kStep_s); }});
  reset_ = make_action(this, {.text = "Reset",
                              .shortcut = QKeySequence("Ctrl+R"),
                              .tip = "Back to t = 0 with the current settings (Ctrl+R)",
                              .icon = style()->standardIcon(QStyle::SP_MediaSkipBackward),
                              .triggered = [this] { emit reset_requested(); }});
  addActions({run_, step_, reset_, record});
  addSeparator();

  addWidget(new QLabel(" Speed "));
  speed_ = new QSlider(Qt::Horizontal);
  speed_->setRange(0, kLastSpeed);
  speed_->setPageStep(1);
  speed_->setTickPosition(QSlider::TicksBelow);
  speed_->setTickInterval(1);
  speed_->setFixedWidth(150);
  speed_->setValue(pos_of(1.0));
  speed_->setToolTip(
      "Simulated seconds per real second: 0.1×, 0.2×, 0.5×, 1×, 2×, 5×, 10×, 20×, 50×, 100×");
  addWidget(speed_);
  speed_label_ = new QLabel(speed_text(1.0));
  speed_label_->setMinimumWidth(48);
  addWidget(speed_label_);
  connect(speed_, &QSlider::valueChanged, this, [this](int pos) {
    const double s = speed_of(pos);
    speed_label_->setText(speed_text(s));
    emit speed_changed(s);
  });
  addSeparator();

  addWidget(new QLabel(" Plot window "));
  window_s_ = new QDoubleSpinBox;
  window_s_->setRange(5.0, 3600.0);
  window_s_->setDecimals(0);
  window_s_->setSuffix(" s");
  window_s_->setValue(plots->window_s());
  window_s_->setKeyboardTracking(false);
  window_s_->setToolTip("The plots scroll over the last this many seconds");
  addWidget(window_s_);
  connect(window_s_, qOverload<double>(&QDoubleSpinBox::valueChanged), plots,
          &PlotPanel::set_window_s);
  whole_run_ = new QCheckBox("Whole run");
  whole_run_->setToolTip("Show the run from t = 0 instead of a scrolling window");
  addWidget(whole_run_);
  connect(whole_run_, &QCheckBox::toggled, plots, &PlotPanel::set_whole_run);
  live_ = make_action(
      this, {.text = "Follow live",
             .tip = "Unchecked (or after a zoom or pan) the plots stop scrolling so you can "
                    "inspect",
             .checked = true,
             .toggled = [plots](bool on) { plots->set_scrolling_paused(!on); }});
  addAction(live_);
  connect(plots, &PlotPanel::scrolling_paused_changed, this, [this](bool paused) {
    const QSignalBlocker block(live_);
    live_->setChecked(!paused);
  });
  addSeparator();
  reset_view_ = make_action(this, {.text = "Reset view",
                                   .tip = "Back to the front view of the arm (or double-click it)",
                                   .triggered = [arm] { arm->reset_view(); }});
  addAction(reset_view_);
}

void RunToolbar::show_running(bool running) {
  const QSignalBlocker block(run_);
  run_->setChecked(running);
  run_->setText(running ? "Pause" : "Run");
  run_->setIcon(style()->standardIcon(running ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
  step_->setEnabled(!running);
}

double RunToolbar::speed() const { return speed_of(speed_->value()); }

void RunToolbar::set_speed(double factor) {
  speed_->setValue(pos_of(std::clamp(factor, 0.1, 100.0)));
}

void RunToolbar::set_plot_window(double seconds) { window_s_->setValue(seconds); }

}  // namespace smarm::ui
