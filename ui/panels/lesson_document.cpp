#include "ui/panels/lesson_document.hpp"

#include <QBuffer>
#include <QDir>
#include <QFile>
#include <QImage>
#include <QImageReader>
#include <QPainter>
#include <QUrl>
#include <filesystem>

#include "core/base/file_io.hpp"
#include "core/base/text.hpp"

namespace smarm::ui {

namespace {

namespace fs = std::filesystem;

QImage make_placeholder() {
  QImage img(180, 24, QImage::Format_ARGB32_Premultiplied);
  img.fill(QColor("#eeeeee"));
  QPainter p(&img);
  p.setPen(QColor("#888888"));
  p.drawRect(0, 0, img.width() - 1, img.height() - 1);
  p.drawText(img.rect(), Qt::AlignCenter, "image not shown");
  return img;
}

const QImage& placeholder() {
  static const QImage img = make_placeholder();
  return img;
}

// Decodes an image of a common format within the side and the pixels left (the header says
// the size before anything is allocated for the pixels).
QImage decoded(const QByteArray& bytes, long long& pixels_left, QString* why) {
  QBuffer buffer;
  buffer.setData(bytes);
  buffer.open(QIODevice::ReadOnly);
  QImageReader reader(&buffer);
  const QByteArray format = reader.format();
  if (format != "png" && format != "jpeg" && format != "jpg" && format != "gif" &&
      format != "bmp") {
    *why = "not a PNG, JPEG, GIF or BMP image";
    return {};
  }
  const QSize size = reader.size();
  if (!size.isValid() || size.width() > kMaxLessonImageSide_px ||
      size.height() > kMaxLessonImageSide_px) {
    *why = QString("larger than %1 × %1 pixels").arg(kMaxLessonImageSide_px);
    return {};
  }
  const long long pixels = static_cast<long long>(size.width()) * size.height();
  if (pixels > pixels_left) {
    *why = QString("the step's images together are over %1 million pixels")
               .arg(kMaxLessonImagePixels >> 20);
    return {};
  }
  QImage img = reader.read();
  if (img.isNull()) {
    *why = "cannot be decoded (" + reader.errorString() + ")";
  } else {
    pixels_left -= pixels;
  }
  return img;
}

}  // namespace

LessonDocument::LessonDocument(QString folder, QObject* parent)
    : QTextDocument(parent), folder_(std::move(folder)) {}

QVariant LessonDocument::loadResource(int type, const QUrl& name) {
  // Whatever is returned here is final: a null answer would let QTextDocument read the file
  // itself, past every check.
  if (type != QTextDocument::ImageResource) return QByteArray(" ");
  QString why;
  QImage img = image(name, &why);
  if (img.isNull()) {
    notes_ << QString::fromStdString(excerpt(name.toString().toStdString())) + ": " + why;
    img = placeholder();
  }
  // Kept: an image named many times is read (or refused) once.
  addResource(type, name, img);
  return img;
}

QImage LessonDocument::image(const QUrl& name, QString* why) const {
  if (folder_.isEmpty()) {
    *why = "images are shown only in a lesson read from a file, from its folder";
    return {};
  }
  const QString scheme = name.scheme().toLower();
  if (folder_.startsWith(":/")) {
    // A built-in lesson: its own folder of the program's resources, nothing else.
    if (!scheme.isEmpty() && scheme != "qrc") {
      *why = "not a file of the lesson's folder";
      return {};
    }
    const QString path =
        QDir::cleanPath(scheme == "qrc" ? ":" + name.path() : folder_ + "/" + name.path());
    if (!path.startsWith(folder_ + "/")) {
      *why = "not in the lesson's folder";
      return {};
    }
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly) || f.size() > static_cast<qint64>(kMaxLessonImageBytes)) {
      *why = "no such image in the lesson's folder";
      return {};
    }
    return decoded(f.readAll(), pixels_left_, why);
  }
  if (!scheme.isEmpty() && scheme != "file") {
    *why = "not a file of the lesson's folder (remote and data: images are not shown)";
    return {};
  }
  const QString local = scheme == "file" ? name.toLocalFile() : name.path();
  const fs::path folder(folder_.toStdString());
  fs::path file(local.toStdString());
  if (file.is_relative()) file = folder / file;
  std::error_code ec;
  std::error_code folder_ec;
  const fs::path real = fs::canonical(file, ec);
  const fs::path real_folder = fs::canonical(folder, folder_ec);
  if (real.empty() || real_folder.empty()) {
    *why = "no such file";
    return {};
  }
  const fs::path inside = real.lexically_relative(real_folder);
  if (inside.empty() || *inside.begin() == "..") {
    *why = "not in the lesson's folder";
    return {};
  }
  std::string bytes;
  try {
    // Opened without blocking, checked to be a regular file of bounded size before a byte is
    // read (core/base/file_io.hpp).
    bytes = read_file(real, kMaxLessonImageBytes);
  } catch (const FileError& e) {
    std::string what = e.what();
    if (what.starts_with(real.string() + ": ")) what.erase(0, real.string().size() + 2);
    *why = QString::fromStdString(what);
    return {};
  }
  return decoded(QByteArray(bytes.data(), static_cast<int>(bytes.size())), pixels_left_, why);
}

}  // namespace smarm::ui
