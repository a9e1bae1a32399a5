// The document of a lesson step's text in the Lesson panel. It shows images only from the
// lesson's own folder (docs/lessons.md, "Images"): a regular file, inside the folder once
// links are resolved, of at most kMaxLessonImageBytes, decoded to at most
// kMaxLessonImagePixels, opened without blocking (a pipe or a device is refused before it is
// read). Anything else (another folder, /dev/zero, a FIFO, a remote or data: URL, another
// program resource) shows a placeholder and a note saying why; nothing blocks the window.
#pragma once

#include <QStringList>
#include <QTextDocument>
#include <cstddef>

namespace smarm::ui {

inline constexpr std::size_t kMaxLessonImageBytes = 8u << 20;
inline constexpr int kMaxLessonImageSide_px = 2048;
/// Pixels of all the images of a step together, at most (decoding is what takes the time).
inline constexpr long long kMaxLessonImagePixels = 8LL << 20;

class LessonDocument : public QTextDocument {
  Q_OBJECT

 public:
  /// Images come from `folder`: a lesson file's folder, ":/lessons" for the built-in ones, or
  /// "" (none is shown).
  explicit LessonDocument(QString folder, QObject* parent = nullptr);

  /// One line per image not shown: "x.png: not in the lesson's folder".
  const QStringList& notes() const { return notes_; }

 protected:
  QVariant loadResource(int type, const QUrl& name) override;

 private:
  /// The image `name` names, or a null image with the reason in `why`.
  QImage image(const QUrl& name, QString* why) const;

  QString folder_;
  QStringList notes_;
  mutable long long pixels_left_ = kMaxLessonImagePixels;  ///< Not decoded yet.
};

}  // namespace smarm::ui
