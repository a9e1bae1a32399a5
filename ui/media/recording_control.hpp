// File ▸ Record video as the window runs it (docs/recording.md): the Record action, checked
// while a recording runs, the status bar's "● REC 0:12 talk.mp4", and starting, stopping and
// saving a LiveRecorder of one part of the window.
#pragma once

#include <QObject>
#include <QString>
#include <functional>

#include "ui/media/recorder.hpp"

class QAction;
class QImage;
class QLabel;
class QWidget;

namespace smarm::ui {

class RecordingControl : public QObject {
  Q_OBJECT

 public:
  /// What a recording needs of the window it records.
  struct Window {
    QWidget* widget = nullptr;                 ///< Parent of the dialogs.
    std::function<bool(RecordPart)> shows;     ///< Whether the part is on screen.
    std::function<QImage(RecordPart)> render;  ///< A picture of it; must not run the event loop.
    std::function<QString()> suggested_name;   ///< The file name to offer ("demo.mp4").
  };
  explicit RecordingControl(Window window, QObject* parent = nullptr);

  /// Record (the toolbar's and the File menu's): pressed, it asks what to record and where,
  /// and starts; pressed again, it stops and saves. Its check mark follows the recording.
  QAction* action() const { return action_; }
  /// "● REC m:ss FILE" while recording, hidden otherwise (for the status bar).
  QLabel* status_label() const { return status_; }
  bool active() const { return recorder_->active(); }

  /// Starts recording; false with the reason (nothing started) when it cannot: already
  /// recording, the part hidden, the file not writable.
  bool start(const RecordingRequest& request, QString* error = nullptr);
  /// Stops and saves (nothing to do when not recording); false with the reason (no file
  /// left) when it cannot.
  bool stop(QString* error = nullptr);

 signals:
  /// Pressing Record failed, or a recording stopped on its own (a full disk): the title of
  /// the failure and its reason.
  void failed(const QString& title, const QString& message);
  /// A recording was saved: "Saved talk.mp4: 12.3 s, 369 frames (MP4, H.264)".
  void saved(const QString& message);

 private:
  void pressed(bool on);
  void update_status();

  Window window_;
  LiveRecorder* recorder_;
  QAction* action_;
  QLabel* status_;
};

}  // namespace smarm::ui
