#include "ui/media/background_encoder.hpp"

#include <cassert>

namespace smarm::ui {

BackgroundEncoder::BackgroundEncoder(std::unique_ptr<VideoEncoder> encoder, std::size_t max_queued)
    : encoder_(std::move(encoder)),
      max_queued_(std::max<std::size_t>(1, max_queued)),
      fps_(encoder_->fps()),
      frames_(encoder_->frames()),
      thread_([this] { run(); }) {}

BackgroundEncoder::~BackgroundEncoder() {
  {
    std::lock_guard lock(mutex_);
    abandoned_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

bool BackgroundEncoder::can_add() const {
  std::lock_guard lock(mutex_);
  return queue_.size() < max_queued_;
}

void BackgroundEncoder::add(const QImage& image, int count) {
  assert(count >= 1);
  {
    std::lock_guard lock(mutex_);
    queue_.push_back({image, count});
  }
  frames_ += count;
  wake_.notify_one();
}

void BackgroundEncoder::repeat(int count) {
  std::unique_lock lock(mutex_);
  if (!queue_.empty()) {
    queue_.back().count += count;  // not yet taken by the thread: it grows in place
  } else {
    // The thread has taken every image; it remembers the last one it encoded.
    queue_.push_back({QImage(), count});
  }
  lock.unlock();
  frames_ += count;
  wake_.notify_one();
}

std::optional<std::string> BackgroundEncoder::failure() const {
  std::lock_guard lock(mutex_);
  return failure_;
}

int BackgroundEncoder::finish() {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
  }
  wake_.notify_all();
  thread_.join();
  thread_ = std::thread([] {});  // the destructor joins one
  if (failure_) throw VideoError(*failure_);
  encoder_->finish();
  return encoder_->frames();
}

void BackgroundEncoder::run() {
  QImage last;
  for (;;) {
    Job job;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [this] { return abandoned_ || closing_ || !queue_.empty(); });
      if (abandoned_ || failure_ || queue_.empty()) return;  // abandoned, failed or all done
      job = std::move(queue_.front());
      queue_.pop_front();
    }
    if (!job.image.isNull()) last = std::move(job.image);
    try {
      for (int i = 0; i < job.count && !last.isNull(); ++i) {
        encoder_->add_frame(last);
        std::lock_guard lock(mutex_);
        if (abandoned_) return;
      }
    } catch (const VideoError& e) {
      std::lock_guard lock(mutex_);
      failure_ = e.what();
      queue_.clear();
      return;
    }
  }
}

}  // namespace smarm::ui
