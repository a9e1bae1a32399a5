#include "ui/plots/pop_out_window.hpp"

#include <QBoxLayout>
#include <QSplitter>
#include <QVBoxLayout>

namespace smarm::ui {

PopOutWindow::PopOutWindow(QWidget* content, const QString& title)
    : QWidget(nullptr, Qt::Window), content_(content), home_(content->parentWidget()) {
  setAttribute(Qt::WA_DeleteOnClose);
  setWindowTitle(title);
  if (auto* splitter = qobject_cast<QSplitter*>(home_.data())) {
    index_ = splitter->indexOf(content);
  } else if (auto* box = home_ ? qobject_cast<QBoxLayout*>(home_->layout()) : nullptr) {
    index_ = box->indexOf(content);
    stretch_ = index_ >= 0 ? box->stretch(index_) : 0;
  }
  const QSize size = content->size();
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(content);
  content->show();
  // Twice as large as it was, within reason: the point of popping it out.
  resize(std::max(640, size.width() * 2), std::max(420, size.height() * 2));
}

PopOutWindow::~PopOutWindow() {
  if (!content_) return;
  if (auto* splitter = qobject_cast<QSplitter*>(home_.data())) {
    splitter->insertWidget(index_, content_);
  } else if (auto* box = home_ ? qobject_cast<QBoxLayout*>(home_->layout()) : nullptr) {
    box->insertWidget(index_, content_, stretch_);
  } else {
    return;  // its place is gone: it goes with this window
  }
  content_->show();
}

}  // namespace smarm::ui
