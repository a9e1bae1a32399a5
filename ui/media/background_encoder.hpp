// A VideoEncoder fed from the GUI thread and run on a thread of its own (docs/recording.md):
// a live recording's frames are encoded while the window goes on drawing, so the window's
// frame rate and the video's do not pay for the encoder.
#pragma once

#include <QImage>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "ui/media/video_encoder.hpp"

namespace smarm::ui {

class BackgroundEncoder {
 public:
  /// Takes the encoder (opened, with its temporary file) and starts the encoding thread.
  /// At most `max_queued` images wait to be encoded; beyond them add() repeats the last.
  explicit BackgroundEncoder(std::unique_ptr<VideoEncoder> encoder, std::size_t max_queued = 8);
  /// Abandons: the thread stops and the encoder removes its temporary (the old file stays).
  ~BackgroundEncoder();
  BackgroundEncoder(const BackgroundEncoder&) = delete;
  BackgroundEncoder& operator=(const BackgroundEncoder&) = delete;

  /// Whether another image can be queued now; when not, repeat() the last one instead.
  bool can_add() const;
  /// Queues `image` as the next `count` frames (count ≥ 1).
  void add(const QImage& image, int count = 1);
  /// Queues the last image again as the next `count` frames (a frame the machine was too
  /// busy to draw); nothing before the first add().
  void repeat(int count);
  /// The frames queued so far, encoded or not.
  int frames() const { return frames_; }
  int fps() const { return fps_; }
  /// The encoder's first failure (a full disk), after which it encodes nothing more.
  std::optional<std::string> failure() const;
  /// Waits for every queued frame, then writes the file whole. Throws VideoError (and leaves
  /// no file) on a failure. Returns the frames written.
  int finish();

 private:
  struct Job {
    QImage image;
    int count;
  };
  void run();

  std::unique_ptr<VideoEncoder> encoder_;
  const std::size_t max_queued_;
  const int fps_;
  int frames_ = 0;  ///< Queued from the GUI thread (only it reads and writes it).
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Job> queue_;
  bool closing_ = false;    ///< finish(): encode what is queued, then stop.
  bool abandoned_ = false;  ///< The destructor: stop now.
  std::optional<std::string> failure_;
  std::thread thread_;
};

}  // namespace smarm::ui
