// Recordings for slides (docs/recording.md): frames of the window, the 3D view or the plots
// encoded with FFmpeg's libraries to MP4 (H.264), WebM (VP9) or GIF.
//
// The file is written whole or not at all: the frames go to a temporary file beside the
// target (core/base/file_io.hpp's AtomicFile), which finish() renames over it. A recording that
// fails or is abandoned leaves the old file and no temporary.
#pragma once

#include <QImage>
#include <QSize>
#include <QString>
#include <memory>
#include <optional>
#include <stdexcept>

namespace smarm::ui {

/// A recording could not be started or written; the message names the file and the reason.
class VideoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class VideoFormat { mp4, webm, gif };

/// The format a file name asks for, by its extension (.mp4, .webm, .gif; any case), or
/// nothing for another extension.
std::optional<VideoFormat> video_format_of(const QString& path);
/// "MP4 (H.264)", "WebM (VP9)", "GIF".
QString video_format_name(VideoFormat format);
/// The file dialog's filter for the three formats.
QString video_file_filter();

/// Frame rates a recording accepts, frames per second.
inline constexpr int kMinVideoFps = 1;
inline constexpr int kMaxVideoFps = 60;

class VideoEncoder {
 public:
  /// Opens `path` for a video of frames of `size` pixels (rounded down to even sizes for
  /// the H.264 and VP9 encoders) at `fps`. Throws VideoError naming the path: an unknown
  /// extension, an unwritable folder, standard output or a device, a missing encoder.
  VideoEncoder(const QString& path, QSize size, int fps);
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  /// Encodes the next frame. An image of another size is scaled to the video's (a window
  /// resized while recording). Throws VideoError on an encoder or disk failure.
  void add_frame(const QImage& image);
  /// Flushes the encoder, writes the trailer and renames the file over the target. Throws
  /// VideoError (leaving no file) on failure, or when no frame was added.
  void finish();

  VideoFormat format() const;
  QSize size() const;
  int fps() const;
  int frames() const;
  const QString& path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace smarm::ui
