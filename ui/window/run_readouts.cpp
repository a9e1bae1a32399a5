#include "ui/window/run_readouts.hpp"

#include <QLabel>
#include <QStatusBar>

#include "ui/window/run_toolbar.hpp"

namespace smarm::ui {

RunReadouts::RunReadouts(QStatusBar* bar)
    : time_(new QLabel), factor_(new QLabel), steps_(new QLabel), fps_label_(new QLabel) {
  fps_label_->setObjectName("frame_rate");
  for (QLabel* l : {time_, factor_, steps_, fps_label_}) {
    l->setMinimumWidth(150);
    bar->addPermanentWidget(l);
  }
  clock_.start();
}

void RunReadouts::show(const WorkerStatus& st) {
  time_->setText(QString("t = %1 s").arg(st.sim_time_s, 0, 'f', 2));
  factor_->setText(st.running
                       ? QString("speed %1 (asked %2)")
                             .arg(speed_text(st.achieved_factor), speed_text(st.requested_factor))
                       : QString("paused"));
  steps_->setText(QString("solver steps %1").arg(st.solver_steps));
}

void RunReadouts::set_shown(bool shown) {
  for (QLabel* l : {time_, factor_, steps_}) l->setVisible(shown);
}

void RunReadouts::frame_drawn(bool running) {
  ++frames_;
  const double elapsed = clock_.elapsed() / 1000.0;
  if (elapsed < 1.0) return;
  fps_ = frames_ / elapsed;
  frames_ = 0;
  clock_.restart();
  fps_label_->setText(running ? QString("%1 fps").arg(fps_, 0, 'f', 0) : QString());
}

}  // namespace smarm::ui
