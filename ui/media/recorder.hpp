// Recording the window while it runs (docs/recording.md): a frame of the chosen part every
// 1/fps s of wall-clock time, so the video plays at the pace the audience saw; a frame the
// machine was too busy to draw repeats the one before, so the video's time stays true.
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <functional>
#include <memory>

#include "ui/media/background_encoder.hpp"
#include "ui/media/video_encoder.hpp"

class QTimer;
class QWidget;

namespace smarm::ui {

/// What a recording shows.
enum class RecordPart { window, scene, plots };
/// "window", "scene", "plots" (the command line's names).
QString record_part_key(RecordPart part);
/// "The whole window", "The 3D view and X–Y plot", "The time plots".
QString record_part_label(RecordPart part);
std::optional<RecordPart> record_part_of(const QString& key);

/// What File ▸ Record video asks: the part, the frame rate and the file.
struct RecordingRequest {
  QString path;
  RecordPart part = RecordPart::window;
  int fps = 30;
};
/// Asks (remembering the last answers); nothing when the user cancels.
std::optional<RecordingRequest> ask_recording(QWidget* parent, const QString& suggested_name);

class LiveRecorder : public QObject {
  Q_OBJECT

 public:
  explicit LiveRecorder(QObject* parent = nullptr);
  ~LiveRecorder() override;

  /// Starts recording to `path` at `fps` what `grab` draws (called on the GUI thread at each
  /// frame); throws VideoError (nothing started) when the file cannot be written. `grab`
  /// should not run the event loop; if it does, and stop() or abandon() is reached from
  /// inside it, the recording ends cleanly without that frame.
  void start(const QString& path, int fps, std::function<QImage()> grab);
  /// Stops and saves the file; throws VideoError (and leaves no file) when it cannot.
  /// Returns the frames written.
  int stop();
  /// Stops without saving (the old file, if any, stays).
  void abandon();

  bool active() const { return encoder_ != nullptr; }
  /// The video's length so far, seconds, and its frames.
  double seconds() const;
  int frames() const;
  /// The frames drawn so far (the others repeat the one before: the machine was busy).
  int drawn() const { return drawn_; }
  const QString& path() const { return path_; }
  /// The frame rate of the recording (the last one, once stopped).
  int fps() const { return fps_; }

 signals:
  /// A frame could not be written (a full disk): the recording was abandoned.
  void failed(const QString& message);
  /// After each frame.
  void progressed();

 private:
  void tick();
  /// grab_() with grabbing_ set while it runs.
  QImage grab_frame();

  std::function<QImage()> grab_;
  std::unique_ptr<BackgroundEncoder> encoder_;
  QTimer* timer_ = nullptr;
  QElapsedTimer clock_;
  QString path_;
  int fps_ = 30;
  int drawn_ = 0;
  bool grabbing_ = false;  ///< Inside grab_(): a nested tick() or stop() must not grab again.
};

}  // namespace smarm::ui
