#include "ui/panels/lesson_panel.hpp"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QTextBrowser>
#include <QVBoxLayout>

namespace smarm::ui {

LessonPanel::LessonPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  title_ = new QLabel;
  title_->setWordWrap(true);
  QFont f = title_->font();
  f.setBold(true);
  f.setPointSizeF(f.pointSizeF() * 1.2);
  title_->setFont(f);
  layout->addWidget(title_);
  counter_ = new QLabel;
  counter_->setStyleSheet("color: #555555;");
  layout->addWidget(counter_);
  text_ = new QTextBrowser;
  text_->setOpenExternalLinks(false);
  layout->addWidget(text_, 1);
  auto* row = new QHBoxLayout;
  back_ = new QPushButton("◀ Back");
  back_->setToolTip("The step before, as it ended");
  next_ = new QPushButton("Next ▶");
  next_->setToolTip("Carry out the next step: load, change, run to its time");
  close_ = new QPushButton("Close lesson");
  row->addWidget(back_);
  row->addWidget(next_);
  row->addStretch(1);
  row->addWidget(close_);
  layout->addLayout(row);
  connect(next_, &QPushButton::clicked, this, &LessonPanel::next_requested);
  connect(back_, &QPushButton::clicked, this, &LessonPanel::back_requested);
  connect(close_, &QPushButton::clicked, this, &LessonPanel::close_requested);
  show_step(nullptr, 0);
}

void LessonPanel::show_step(const Lesson* lesson, std::size_t index) {
  if (!lesson) {
    title_->setText("No lesson open");
    counter_->clear();
    text_->setHtml(
        "<p>A lesson walks through a demonstration step by step: each step explains, loads a "
        "scenario or changes a setting, and runs to a time.</p><p>Help ▸ Lessons opens one of "
        "the four that come with the workbench, or a lesson file of your own "
        "(docs/lessons.md).</p>");
    back_->setEnabled(false);
    next_->setEnabled(false);
    close_->setEnabled(false);
    return;
  }
  title_->setText(QString::fromStdString(lesson->title));
  counter_->setText(QString("Step %1 of %2").arg(index + 1).arg(lesson->steps.size()));
  const QString text = QString::fromStdString(lesson->steps.at(index).text);
  if (lesson->markdown) {
    text_->setMarkdown(text);  // GitHub's dialect: inline HTML such as <sub> is kept
  } else {
    text_->setHtml(text);
  }
  back_->setEnabled(index > 0);
  next_->setEnabled(index + 1 < lesson->steps.size());
  close_->setEnabled(true);
}

}  // namespace smarm::ui
