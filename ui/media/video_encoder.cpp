#include "ui/media/video_encoder.hpp"

#include <QFileInfo>
#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "core/base/file_io.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/error.h>
#include <libavutil/imgutils.h>
#include <libavutil/log.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

namespace smarm::ui {

std::optional<VideoFormat> video_format_of(const QString& path) {
  const QString ext = QFileInfo(path).suffix().toLower();
  if (ext == "mp4") return VideoFormat::mp4;
  if (ext == "webm") return VideoFormat::webm;
  if (ext == "gif") return VideoFormat::gif;
  return std::nullopt;
}

QString video_format_name(VideoFormat format) {
  switch (format) {
    case VideoFormat::mp4:
      return "MP4 (H.264)";
    case VideoFormat::webm:
      return "WebM (VP9)";
    case VideoFormat::gif:
      return "GIF";
  }
  return {};
}

QString video_file_filter() {
  return "MP4 video, H.264 (*.mp4);;WebM video, VP9 (*.webm);;Animated GIF (*.gif)";
}

namespace {

std::string av_message(int code) {
  std::array<char, AV_ERROR_MAX_STRING_SIZE> text{};
  av_strerror(code, text.data(), text.size());
  return text.data();
}

// GIF has 256 colours a frame. The window's are few and flat (greys, the curves' colours),
// so the palette is the first frame's 40 most frequent colours and a 6×6×6 cube for what
// appears later (the wire glowing red); each pixel takes the nearest entry, through a table
// over 15-bit colours.
class GifPalette {
 public:
  explicit GifPalette(const QImage& first) {
    struct Bin {
      std::uint64_t n = 0, r = 0, g = 0, b = 0;
    };
    std::vector<Bin> bins(1u << 15);
    for (int y = 0; y < first.height(); ++y) {
      const auto* row = reinterpret_cast<const QRgb*>(first.constScanLine(y));
      for (int x = 0; x < first.width(); ++x) {
        Bin& bin = bins[key(row[x])];
        ++bin.n;
        bin.r += qRed(row[x]);
        bin.g += qGreen(row[x]);
        bin.b += qBlue(row[x]);
      }
    }
    std::vector<std::uint32_t> order(bins.size());
    for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
    std::partial_sort(order.begin(), order.begin() + kFrequent, order.end(),
                      [&](std::uint32_t a, std::uint32_t b) { return bins[a].n > bins[b].n; });
    int used = 0;
    for (int i = 0; i < kFrequent && bins[order[i]].n > 0; ++i) {
      const Bin& bin = bins[order[i]];
      colours_[used++] = qRgb(static_cast<int>(bin.r / bin.n), static_cast<int>(bin.g / bin.n),
                              static_cast<int>(bin.b / bin.n));
    }
    for (int r = 0; r < 6; ++r)
      for (int g = 0; g < 6; ++g)
        for (int b = 0; b < 6; ++b) colours_[used++] = qRgb(r * 51, g * 51, b * 51);
    for (int i = used; i < 256; ++i) colours_[i] = colours_[0];
    for (std::uint32_t k = 0; k < lut_.size(); ++k) {
      const int r = static_cast<int>((k >> 10) & 31) * 255 / 31;
      const int g = static_cast<int>((k >> 5) & 31) * 255 / 31;
      const int b = static_cast<int>(k & 31) * 255 / 31;
      int best = 0;
      int best_d = 1 << 30;
      for (int i = 0; i < used; ++i) {
        const int dr = qRed(colours_[i]) - r, dg = qGreen(colours_[i]) - g,
                  db = qBlue(colours_[i]) - b;
        const int d = 2 * dr * dr + 4 * dg * dg + 3 * db * db;  // roughly as the eye weighs
        if (d < best_d) best_d = d, best = i;
      }
      lut_[k] = static_cast<std::uint8_t>(best);
    }
  }

  void fill(const QImage& image, AVFrame& frame) const {
    auto* palette = reinterpret_cast<std::uint32_t*>(frame.data[1]);
    for (int i = 0; i < 256; ++i) palette[i] = 0xff000000u | (colours_[i] & 0xffffffu);
    for (int y = 0; y < image.height(); ++y) {
      const auto* row = reinterpret_cast<const QRgb*>(image.constScanLine(y));
      std::uint8_t* out = frame.data[0] + static_cast<std::ptrdiff_t>(y) * frame.linesize[0];
      for (int x = 0; x < image.width(); ++x) out[x] = lut_[key(row[x])];
    }
  }

 private:
  static constexpr int kFrequent = 40;
  static std::uint32_t key(QRgb c) {
    return (static_cast<std::uint32_t>(qRed(c)) >> 3 << 10) |
           (static_cast<std::uint32_t>(qGreen(c)) >> 3 << 5) |
           (static_cast<std::uint32_t>(qBlue(c)) >> 3);
  }
  std::array<QRgb, 256> colours_{};
  std::array<std::uint8_t, 1u << 15> lut_{};
};

}  // namespace

struct VideoEncoder::Impl {
  QString path;
  VideoFormat format = VideoFormat::mp4;
  QSize size;
  int fps = 30;
  int frames = 0;
  bool finished = false;
  std::unique_ptr<AtomicFile> file;  // the temporary, renamed over the target by finish()
  AVFormatContext* muxer = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* scaler = nullptr;
  std::unique_ptr<GifPalette> palette;

  [[noreturn]] void fail(const std::string& what, int code = 0) const {
    std::string message = path.toStdString() + ": " + what;
    if (code < 0) message += " (" + av_message(code) + ")";
    throw VideoError(message);
  }

  void check(int code, const char* what) const {
    if (code < 0) fail(what, code);
  }

  // Sends a frame (or the end of the stream, nullptr) and writes every packet it gives.
  void encode(AVFrame* f) {
    check(avcodec_send_frame(codec, f), "the encoder refused a frame");
    for (;;) {
      const int got = avcodec_receive_packet(codec, packet);
      if (got == AVERROR(EAGAIN) || got == AVERROR_EOF) return;
      check(got, "the encoder failed");
      // Each frame lasts 1/fps: without a duration the MP4 edit list cuts the last one.
      if (packet->duration == 0) packet->duration = 1;
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      check(av_interleaved_write_frame(muxer, packet), "cannot write the video");
    }
  }

  ~Impl() {
    sws_freeContext(scaler);
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&codec);
    if (muxer) {
      if (muxer->pb) avio_closep(&muxer->pb);
      avformat_free_context(muxer);
    }
    if (file && !finished) file->discard();
  }
};

VideoEncoder::VideoEncoder(const QString& path, QSize size, int fps) : impl_(new Impl) {
  Impl& d = *impl_;
  d.path = path;
  d.fps = fps;
  av_log_set_level(AV_LOG_ERROR);  // the encoders' banners are not for the user; errors are
  const auto format = video_format_of(path);
  if (!format) {
    const std::string ext = QFileInfo(path).suffix().toStdString();
    d.fail((ext.empty() ? std::string("no extension") : "unknown video format \"." + ext + "\"") +
           " (give a name ending in .mp4, .webm or .gif)");
  }
  d.format = *format;
  if (fps < kMinVideoFps || fps > kMaxVideoFps) {
    d.fail("a frame rate of " + std::to_string(fps) + " fps is outside " +
           std::to_string(kMinVideoFps) + " … " + std::to_string(kMaxVideoFps) + " fps");
  }
  const bool even = d.format != VideoFormat::gif;  // 4:2:0 chroma needs even sizes
  d.size =
      QSize(even ? size.width() & ~1 : size.width(), even ? size.height() & ~1 : size.height());
  if (d.size.width() < 16 || d.size.height() < 16) {
    d.fail("a frame of " + std::to_string(size.width()) + "×" + std::to_string(size.height()) +
           " pixels is too small to record");
  }
  try {
    d.file = std::make_unique<AtomicFile>(path.toStdString());
  } catch (const FileError& e) {
    throw VideoError(e.what());
  }
  if (d.file->is_standard_output() || d.file->temp_path() == d.file->target()) {
    d.fail("a video is written to a regular file, not to standard output or a device");
  }

  const char* muxer_name = d.format == VideoFormat::mp4    ? "mp4"
                           : d.format == VideoFormat::webm ? "webm"
                                                           : "gif";
  const char* encoder_name = d.format == VideoFormat::mp4    ? "libx264"
                             : d.format == VideoFormat::webm ? "libvpx-vp9"
                                                             : "gif";
  const std::string url = "file:" + d.file->temp_path().string();
  d.check(avformat_alloc_output_context2(&d.muxer, nullptr, muxer_name, url.c_str()),
          "cannot start the video file");
  const AVCodec* encoder = avcodec_find_encoder_by_name(encoder_name);
  if (!encoder) {
    d.fail(std::string("this FFmpeg has no ") + encoder_name +
           " encoder (install Debian's libavcodec59)");
  }
  d.stream = avformat_new_stream(d.muxer, nullptr);
  d.codec = avcodec_alloc_context3(encoder);
  d.frame = av_frame_alloc();
  d.packet = av_packet_alloc();
  if (!d.stream || !d.codec || !d.frame || !d.packet) d.fail("out of memory");

  d.codec->width = d.size.width();
  d.codec->height = d.size.height();
  d.codec->time_base = AVRational{1, fps};
  d.codec->framerate = AVRational{fps, 1};
  d.stream->time_base = d.codec->time_base;
  d.codec->pix_fmt = d.format == VideoFormat::gif ? AV_PIX_FMT_PAL8 : AV_PIX_FMT_YUV420P;
  d.codec->gop_size = 2 * fps;  // a key frame every 2 s: slides can seek
  AVDictionary* options = nullptr;
  if (d.format == VideoFormat::mp4) {
    // The window is flat colour and text: a constant quality that keeps text sharp.
    av_dict_set(&options, "preset", "veryfast", 0);
    av_dict_set(&options, "crf", "20", 0);
    av_dict_set(&options, "profile", "high", 0);
  } else if (d.format == VideoFormat::webm) {
    av_dict_set(&options, "deadline", "realtime", 0);
    av_dict_set(&options, "cpu-used", "8", 0);
    av_dict_set(&options, "row-mt", "1", 0);
    av_dict_set(&options, "crf", "30", 0);
    d.codec->bit_rate = 0;  // constant quality
  }
  if (d.muxer->oformat->flags & AVFMT_GLOBALHEADER) d.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  const int opened = avcodec_open2(d.codec, encoder, &options);
  av_dict_free(&options);
  d.check(opened, "cannot start the encoder");
  d.check(avcodec_parameters_from_context(d.stream->codecpar, d.codec),
          "cannot describe the stream");

  d.frame->format = d.codec->pix_fmt;
  d.frame->width = d.size.width();
  d.frame->height = d.size.height();
  d.check(av_frame_get_buffer(d.frame, 0), "cannot allocate a frame");
  if (d.format != VideoFormat::gif) {
    d.scaler =
        sws_getContext(d.size.width(), d.size.height(), AV_PIX_FMT_BGRA, d.size.width(),
                       d.size.height(), AV_PIX_FMT_YUV420P, SWS_BICUBIC, nullptr, nullptr, nullptr);
    if (!d.scaler) d.fail("cannot convert the frames to YUV");
  }

  d.check(avio_open(&d.muxer->pb, url.c_str(), AVIO_FLAG_WRITE), "cannot write here");
  AVDictionary* muxer_options = nullptr;
  if (d.format == VideoFormat::mp4) av_dict_set(&muxer_options, "movflags", "+faststart", 0);
  const int header = avformat_write_header(d.muxer, &muxer_options);
  av_dict_free(&muxer_options);
  d.check(header, "cannot write the video header");
}

VideoEncoder::~VideoEncoder() = default;

void VideoEncoder::add_frame(const QImage& image) {
  Impl& d = *impl_;
  if (d.finished) d.fail("the recording is already finished");
  QImage picture = image.convertToFormat(QImage::Format_RGB32);  // B, G, R, 0xff in memory
  if (picture.size() != d.size) {
    // One pixel too many (an odd size for H.264) is cut; a resized window is scaled.
    const QSize extra = picture.size() - d.size;
    picture =
        (extra.width() >= 0 && extra.width() <= 1 && extra.height() >= 0 && extra.height() <= 1)
            ? picture.copy(QRect(QPoint(0, 0), d.size))
            : picture.scaled(d.size, Qt::IgnoreAspectRatio, Qt::SmoothTransformation);
  }
  d.check(av_frame_make_writable(d.frame), "cannot reuse the frame");
  if (d.format == VideoFormat::gif) {
    if (!d.palette) d.palette = std::make_unique<GifPalette>(picture);
    d.palette->fill(picture, *d.frame);
  } else {
    const std::uint8_t* planes[1] = {picture.constBits()};
    const int strides[1] = {static_cast<int>(picture.bytesPerLine())};
    sws_scale(d.scaler, planes, strides, 0, d.size.height(), d.frame->data, d.frame->linesize);
  }
  d.frame->pts = d.frames;
  d.encode(d.frame);
  ++d.frames;
}

void VideoEncoder::finish() {
  Impl& d = *impl_;
  if (d.finished) return;
  if (d.frames == 0) d.fail("no frame was recorded");
  d.encode(nullptr);
  d.check(av_write_trailer(d.muxer), "cannot finish the video");
  d.check(avio_closep(&d.muxer->pb), "cannot close the video");
  try {
    d.file->commit();
  } catch (const FileError& e) {
    throw VideoError(e.what());
  }
  d.finished = true;
}

VideoFormat VideoEncoder::format() const { return impl_->format; }
QSize VideoEncoder::size() const { return impl_->size; }
int VideoEncoder::fps() const { return impl_->fps; }
int VideoEncoder::frames() const { return impl_->frames; }
const QString& VideoEncoder::path() const { return impl_->path; }

}  // namespace smarm::ui
