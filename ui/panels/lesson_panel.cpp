#include "ui/panels/lesson_panel.hpp"

#include <QAbstractTextDocumentLayout>
#include <QDesktopServices>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QTextBrowser>
#include <QUrl>
#include <QVBoxLayout>
#include <cmath>

#include "ui/panels/lesson_document.hpp"
#include "ui/widgets/relative_font.hpp"

namespace smarm::ui {

namespace {

QString value_text(double v) { return std::isnan(v) ? "nan" : QString::number(v, 'g', 4); }

}  // namespace

LessonPanel::LessonPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->setSpacing(3);
  title_ = new QLabel;
  title_->setWordWrap(true);
  keep_font_relative(title_, 1.1, true);
  layout->addWidget(title_);
  counter_ = new QLabel;
  counter_->setStyleSheet("color: #555555;");
  layout->addWidget(counter_);
  text_ = new QTextBrowser;
  // A link is not followed inside the panel (it would replace the step's text with whatever
  // it names); a web link opens in the browser.
  text_->setOpenLinks(false);
  connect(text_, &QTextBrowser::anchorClicked, this, [](const QUrl& url) {
    if (url.scheme() == "http" || url.scheme() == "https") QDesktopServices::openUrl(url);
  });
  layout->addWidget(text_, 1);
  notes_ = new QLabel;
  notes_->setObjectName("lesson_notes");
  notes_->setWordWrap(true);
  notes_->setStyleSheet("color: #8a5a00;");
  notes_->hide();
  layout->addWidget(notes_);
  checks_ = new QLabel;
  checks_->setWordWrap(true);
  checks_->setTextFormat(Qt::RichText);
  checks_->hide();
  layout->addWidget(checks_);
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
  // Every step gets a document of its own: its images are loaded once, by the lesson's
  // rules (LessonDocument), and the one before goes with its images.
  auto* doc =
      new LessonDocument(lesson ? QString::fromStdString(lesson->folder) : QString(), text_);
  expect_.clear();
  if (!lesson) {
    title_->setText("No lesson open");
    counter_->clear();
    doc->setHtml(
        "<p>A lesson walks through a demonstration step by step: each step explains, loads a "
        "scenario or changes a setting, and runs to a time.</p><p>Help ▸ Lessons opens one of "
        "the four that come with the workbench, or a lesson file of your own "
        "(docs/lessons.md).</p>");
    back_->setEnabled(false);
    next_->setEnabled(false);
    close_->setEnabled(false);
  } else {
    const LessonStep& st = lesson->steps.at(index);
    title_->setText(QString::fromStdString(lesson->title));
    counter_->setText(QString("Step %1 of %2").arg(index + 1).arg(lesson->steps.size()));
    doc->setHtml(QString::fromStdString(st.html));  // checked HTML (core/lesson/lesson_text.hpp)
    expect_ = st.expect;
    back_->setEnabled(index > 0);
    next_->setEnabled(index + 1 < lesson->steps.size());
    close_->setEnabled(true);
  }
  doc->setDefaultFont(text_->font());
  text_->setDocument(doc);
  if (document_) document_->deleteLater();
  document_ = doc;
  // Laid out now, so that its images are loaded (or refused) before the notes are shown.
  doc->setTextWidth(text_->viewport()->width());
  doc->documentLayout()->documentSize();
  const QStringList& notes = doc->notes();
  notes_->setToolTip(notes.join("\n"));
  notes_->setText(
      notes.isEmpty()
          ? QString()
          : "Not shown: " + notes.front() +
                (notes.size() > 1 ? QString(" (and %1 more)").arg(notes.size() - 1) : QString()));
  notes_->setVisible(!notes.isEmpty());
  show_checks({});
}

void LessonPanel::show_checks(const std::vector<Expectation::Outcome>& outcomes) {
  QStringList lines;
  QStringList plain;
  for (std::size_t i = 0; i < expect_.size(); ++i) {
    const QString text = QString::fromStdString(expect_[i].text());
    const QString claim = text.toHtmlEscaped();
    if (i >= outcomes.size()) {
      plain << "… " + text;
    } else {
      plain << QString("%1 %2 (%3, %4)")
                   .arg(outcomes[i].holds ? "✓" : "✗", text, value_text(outcomes[i].lhs),
                        value_text(outcomes[i].rhs));
    }
    if (i >= outcomes.size()) {
      lines << "<span style='color:#777777'>… " + claim + " (at the step's end)</span>";
    } else if (outcomes[i].holds) {
      lines << QString(
                   "<span style='color:#1a7f37'>✓ %1</span> <span style='color:#777777'>"
                   "(%2, %3)</span>")
                   .arg(claim, value_text(outcomes[i].lhs), value_text(outcomes[i].rhs));
    } else {
      lines << QString(
                   "<span style='color:#c0262d'>✗ %1</span> <span style='color:#777777'>"
                   "(%2, %3)</span>")
                   .arg(claim, value_text(outcomes[i].lhs), value_text(outcomes[i].rhs));
    }
  }
  checks_plain_ = plain.join("\n");
  checks_->setText(lines.join("<br>"));
  checks_->setVisible(!lines.isEmpty());
}

QString LessonPanel::checks_text() const { return checks_plain_; }

QString LessonPanel::notes_text() const { return notes_->isVisible() ? notes_->text() : QString(); }

}  // namespace smarm::ui
