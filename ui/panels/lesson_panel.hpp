// The Lesson tab (docs/lessons.md): the lesson's title, the step's text, whether the step's
// claims about the run hold, Back and Next. It shows and asks; the window carries the steps
// out.
#pragma once

#include <QWidget>
#include <optional>
#include <vector>

#include "core/lesson/lesson.hpp"

class QLabel;
class QPushButton;
class QTextBrowser;

namespace smarm::ui {

class LessonDocument;

class LessonPanel : public QWidget {
  Q_OBJECT

 public:
  explicit LessonPanel(QWidget* parent = nullptr);

  /// Shows step `index` of `lesson` (no lesson: an invitation to open one); its claims wait
  /// for the step's end.
  void show_step(const Lesson* lesson, std::size_t index);
  /// The step's claims as they came out at its end, one per expectation (in order).
  void show_checks(const std::vector<Expectation::Outcome>& outcomes);

  QPushButton* next_button() const { return next_; }
  QPushButton* back_button() const { return back_; }
  QTextBrowser* text() const { return text_; }
  /// What the panel says of the claims ("✓ theta_deg > 20 (38.9 > 20)" a line), and of the
  /// images not shown.
  QString checks_text() const;
  QString notes_text() const;

 signals:
  void next_requested();
  void back_requested();
  void close_requested();

 private:
  QLabel* title_;
  QLabel* counter_;
  QTextBrowser* text_;
  LessonDocument* document_ = nullptr;
  QLabel* notes_;
  QLabel* checks_;
  QString checks_plain_;
  QPushButton* back_;
  QPushButton* next_;
  QPushButton* close_;
  std::vector<Expectation> expect_;  ///< The claims of the step shown.
};

}  // namespace smarm::ui
