// The Lesson tab (docs/lessons.md): the lesson's title, the step's text, Back and Next. It
// shows and asks; the window carries the steps out.
#pragma once

#include <QWidget>

#include "core/scenario/lesson.hpp"

class QLabel;
class QPushButton;
class QTextBrowser;

namespace smarm::ui {

class LessonPanel : public QWidget {
  Q_OBJECT

 public:
  explicit LessonPanel(QWidget* parent = nullptr);

  /// Shows step `index` of `lesson` (no lesson: an invitation to open one).
  void show_step(const Lesson* lesson, std::size_t index);

  QPushButton* next_button() const { return next_; }
  QPushButton* back_button() const { return back_; }
  QTextBrowser* text() const { return text_; }

 signals:
  void next_requested();
  void back_requested();
  void close_requested();

 private:
  QLabel* title_;
  QLabel* counter_;
  QTextBrowser* text_;
  QPushButton* back_;
  QPushButton* next_;
  QPushButton* close_;
};

}  // namespace smarm::ui
