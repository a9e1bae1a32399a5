#include "ui/media/recorder.hpp"

#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QTimer>
#include <cmath>

namespace smarm::ui {

QString record_part_key(RecordPart part) {
  switch (part) {
    case RecordPart::window:
      return "window";
    case RecordPart::scene:
      return "scene";
    case RecordPart::plots:
      return "plots";
  }
  return {};
}

QString record_part_label(RecordPart part) {
  switch (part) {
    case RecordPart::window:
      return "The whole window";
    case RecordPart::scene:
      return "The 3D view and the X–Y plot";
    case RecordPart::plots:
      return "The time plots";
  }
  return {};
}

std::optional<RecordPart> record_part_of(const QString& key) {
  for (RecordPart p : {RecordPart::window, RecordPart::scene, RecordPart::plots})
    if (record_part_key(p) == key) return p;
  return std::nullopt;
}

std::optional<RecordingRequest> ask_recording(QWidget* parent, const QString& suggested_name) {
  QSettings settings;
  QDialog dialog(parent);
  dialog.setWindowTitle("Record video");
  auto* form = new QFormLayout(&dialog);
  auto* what = new QComboBox;
  for (RecordPart p : {RecordPart::window, RecordPart::scene, RecordPart::plots})
    what->addItem(record_part_label(p), record_part_key(p));
  what->setCurrentIndex(
      std::max(0, what->findData(settings.value("record/part", "window").toString())));
  auto* fps = new QSpinBox;
  fps->setRange(kMinVideoFps, kMaxVideoFps);
  fps->setSuffix(" fps");
  fps->setValue(std::clamp(settings.value("record/fps", 30).toInt(), kMinVideoFps, kMaxVideoFps));
  form->addRow("Record", what);
  form->addRow("Frame rate", fps);
  auto* note = new QLabel(
      "The video plays at the pace the window runs: at 10× speed one second of video is ten "
      "simulated seconds. Press Record again to stop and save.\n\n"
      "For a video at an exact simulated speed, record headless: smarm-workbench --record "
      "OUT.mp4 --from 0 --to 60 --fps 30 --speed 5.");
  note->setWordWrap(true);
  form->addRow(note);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  buttons->button(QDialogButtonBox::Ok)->setText("Choose the file…");
  form->addRow(buttons);
  QObject::connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
  QObject::connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  if (dialog.exec() != QDialog::Accepted) return std::nullopt;
  const QString last = settings.value("record/folder").toString();
  QString path = QFileDialog::getSaveFileName(
      parent, "Record video to", last.isEmpty() ? suggested_name : last + "/" + suggested_name,
      video_file_filter());
  if (path.isEmpty()) return std::nullopt;
  if (QFileInfo(path).suffix().isEmpty()) path += ".mp4";
  RecordingRequest r;
  r.path = path;
  r.part = *record_part_of(what->currentData().toString());
  r.fps = fps->value();
  settings.setValue("record/part", record_part_key(r.part));
  settings.setValue("record/fps", r.fps);
  settings.setValue("record/folder", QFileInfo(path).absolutePath());
  return r;
}

LiveRecorder::LiveRecorder(QObject* parent) : QObject(parent), timer_(new QTimer(this)) {
  timer_->setTimerType(Qt::PreciseTimer);
  connect(timer_, &QTimer::timeout, this, &LiveRecorder::tick);
}

LiveRecorder::~LiveRecorder() = default;

void LiveRecorder::start(const QString& path, int fps, std::function<QImage()> grab) {
  if (grabbing_) throw VideoError("a frame of the previous recording is being drawn: try again");
  abandon();
  drawn_ = 0;
  grab_ = std::move(grab);
  const QImage first = grab_frame();
  auto encoder =
      std::make_unique<BackgroundEncoder>(std::make_unique<VideoEncoder>(path, first.size(), fps));
  encoder->add(first);
  encoder_ = std::move(encoder);
  path_ = path;
  fps_ = fps;
  clock_.start();
  timer_->start(std::max(1, static_cast<int>(std::lround(1000.0 / fps))));
  emit progressed();
}

void LiveRecorder::tick() {
  if (!encoder_ || grabbing_) return;
  if (const auto failure = encoder_->failure()) {
    abandon();
    emit failed(QString::fromStdString(*failure));
    return;
  }
  // The frames due by now: those the clock has passed, the first at t = 0.
  const auto due = static_cast<int>(std::floor(clock_.nsecsElapsed() * 1e-9 * encoder_->fps())) + 1;
  if (encoder_->frames() >= due) return;
  if (!encoder_->can_add()) {
    // The encoder is behind: the video repeats the last frame rather than wait for it.
    encoder_->repeat(due - encoder_->frames());
    emit progressed();
    return;
  }
  const QImage image = grab_frame();
  // A grab that ran the event loop may have let the user stop (or a failure abandon) the
  // recording meanwhile: then there is no encoder to write to any more.
  if (!encoder_) return;
  encoder_->add(image, due - encoder_->frames());
  emit progressed();
}

int LiveRecorder::stop() {
  if (!encoder_) return 0;
  timer_->stop();
  // The last frame: the state as the recording stopped; unless a frame is being grabbed now
  // (stop() was reached from inside that grab), whose frame the video then goes without.
  if (!grabbing_) tick();
  if (!encoder_) return 0;  // tick() found a failure and said so
  std::unique_ptr<BackgroundEncoder> encoder = std::move(encoder_);
  return encoder->finish();  // throws, and the encoder's destructor removes the temporary
}

QImage LiveRecorder::grab_frame() {
  // A copy: a grab that re-enters start() must not destroy the function it is running in.
  const std::function<QImage()> grab = grab_;
  grabbing_ = true;
  ++drawn_;
  struct Reset {
    bool& flag;
    ~Reset() { flag = false; }
  } reset{grabbing_};
  return grab();
}

void LiveRecorder::abandon() {
  timer_->stop();
  encoder_.reset();
}

double LiveRecorder::seconds() const {
  return encoder_ ? static_cast<double>(encoder_->frames()) / encoder_->fps() : 0.0;
}

int LiveRecorder::frames() const { return encoder_ ? encoder_->frames() : 0; }

}  // namespace smarm::ui
