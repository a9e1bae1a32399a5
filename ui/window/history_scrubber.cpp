#include "ui/window/history_scrubber.hpp"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <algorithm>
#include <cmath>

namespace smarm::ui {

HistoryScrubber::HistoryScrubber(const RunHistory& history, QWidget* parent)
    : QWidget(parent),
      history_(history),
      play_(new QPushButton("▶ Play")),
      slider_(new QSlider(Qt::Horizontal)),
      label_(new QLabel("live")),
      live_(new QPushButton("Back to live")) {
  auto* row = new QHBoxLayout(this);
  row->setContentsMargins(0, 0, 0, 0);
  play_->setToolTip("Replay: play the log through the 3D view and the plots at the set speed");
  play_->setCheckable(true);
  play_->setVisible(false);
  row->addWidget(play_);
  row->addWidget(new QLabel("History"));
  slider_->setRange(0, kSteps);
  slider_->setValue(kSteps);
  slider_->setToolTip(
      "Drag to look back through the run: the 3D view shows the arm then and the "
      "plots mark the time");
  row->addWidget(slider_, 1);
  label_->setMinimumWidth(90);
  row->addWidget(label_);
  live_->setToolTip("Stop looking back: the view and plots follow the simulation again");
  live_->setEnabled(false);
  row->addWidget(live_);
  connect(slider_, &QSlider::sliderMoved, this, [this](int pos) {
    const auto& s = history_.samples();
    if (s.empty()) return;
    emit scrubbed(s.front().t_s + (s.back().t_s - s.front().t_s) * pos / double(kSteps));
  });
  connect(live_, &QPushButton::clicked, this, &HistoryScrubber::live_requested);
  connect(play_, &QPushButton::toggled, this, &HistoryScrubber::play_toggled);
}

void HistoryScrubber::show_cursor(std::optional<double> cursor_s, bool can_go_live) {
  if (slider_->isSliderDown()) return;
  const auto& s = history_.samples();
  {
    const QSignalBlocker block(slider_);
    if (s.empty() || !cursor_s) {
      slider_->setValue(kSteps);
    } else {
      const double span = std::max(1e-9, s.back().t_s - s.front().t_s);
      slider_->setValue(static_cast<int>(std::lround((*cursor_s - s.front().t_s) / span * kSteps)));
    }
  }
  label_->setText(cursor_s ? QString("t = %1 s").arg(*cursor_s, 0, 'f', 2) : QString("live"));
  live_->setEnabled(cursor_s.has_value() && can_go_live);
}

void HistoryScrubber::set_replaying(bool on) {
  play_->setVisible(on);
  if (!on) show_playing(false);
}

void HistoryScrubber::show_playing(bool playing) {
  const QSignalBlocker block(play_);
  play_->setChecked(playing);
  play_->setText(playing ? "❚❚ Pause" : "▶ Play");
}

}  // namespace smarm::ui
