#include "ui/media/recording_control.hpp"

#include <QAction>
#include <QFileInfo>
#include <QImage>
#include <QLabel>
#include <QPainter>
#include <QSignalBlocker>

namespace smarm::ui {
namespace {

QIcon record_icon() {
  QPixmap dot(32, 32);
  dot.fill(Qt::transparent);
  QPainter p(&dot);
  p.setRenderHint(QPainter::Antialiasing);
  p.setPen(Qt::NoPen);
  p.setBrush(QColor(200, 30, 30));
  p.drawEllipse(QRectF(5, 5, 22, 22));
  p.end();
  return QIcon(dot);
}

}  // namespace

RecordingControl::RecordingControl(Window window, QObject* parent)
    : QObject(parent),
      window_(std::move(window)),
      recorder_(new LiveRecorder(this)),
      action_(new QAction(record_icon(), "Record", this)),
      status_(new QLabel(window_.widget)) {
  action_->setCheckable(true);
  action_->setShortcut(QKeySequence("Ctrl+Shift+R"));
  action_->setToolTip(
      "Record a video (MP4, WebM or GIF) of the window, the 3D view or the plots; press again "
      "to stop and save (Ctrl+Shift+R)");
  status_->setStyleSheet("color: #c81e1e; font-weight: bold");
  status_->setVisible(false);
  connect(action_, &QAction::toggled, this, &RecordingControl::pressed);
  connect(recorder_, &LiveRecorder::progressed, this, &RecordingControl::update_status);
  connect(recorder_, &LiveRecorder::failed, this, [this](const QString& message) {
    update_status();
    emit failed("The recording stopped", message);
  });
}

void RecordingControl::pressed(bool on) {
  QString error;
  if (!on) {
    if (!stop(&error)) emit failed("Cannot save the recording", error);
    return;
  }
  {
    const QSignalBlocker block(action_);
    action_->setChecked(false);  // until the recording really starts
  }
  const auto request = ask_recording(window_.widget, window_.suggested_name());
  if (request && !start(*request, &error)) emit failed("Cannot record", error);
}

bool RecordingControl::start(const RecordingRequest& request, QString* error) {
  auto fail = [&](const QString& why) {
    if (error) *error = why;
    const QSignalBlocker block(action_);
    action_->setChecked(recorder_->active());  // a recording under way goes on
    return false;
  };
  if (recorder_->active()) {
    return fail("already recording to " + recorder_->path() + ": stop that recording first");
  }
  if (!window_.shows(request.part)) {
    return fail(record_part_label(request.part) +
                " is hidden: show it (View ▸ Show both) before recording it");
  }
  try {
    recorder_->start(request.path, request.fps,
                     [render = window_.render, part = request.part] { return render(part); });
  } catch (const VideoError& e) {
    return fail(QString::fromStdString(e.what()));
  }
  update_status();
  return true;
}

bool RecordingControl::stop(QString* error) {
  if (!recorder_->active()) return true;
  const QString path = recorder_->path();
  try {
    const int frames = recorder_->stop();
    const auto format = video_format_of(path);
    update_status();
    emit saved(QString("Saved %1: %2 s, %3 frames (%4)")
                   .arg(QFileInfo(path).fileName())
                   .arg(static_cast<double>(frames) / recorder_->fps(), 0, 'f', 1)
                   .arg(frames)
                   .arg(video_format_name(*format)));
    return true;
  } catch (const VideoError& e) {
    update_status();
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
}

void RecordingControl::update_status() {
  const bool on = recorder_->active();
  {
    const QSignalBlocker block(action_);
    action_->setChecked(on);
  }
  action_->setText(on ? "Stop recording" : "Record");
  status_->setVisible(on);
  if (on) {
    const int s = static_cast<int>(recorder_->seconds());
    status_->setText(QString("● REC %1:%2  %3")
                         .arg(s / 60)
                         .arg(s % 60, 2, 10, QChar('0'))
                         .arg(QFileInfo(recorder_->path()).fileName()));
  }
}

}  // namespace smarm::ui
