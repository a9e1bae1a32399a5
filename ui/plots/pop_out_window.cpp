#include "ui/plots/pop_out_window.hpp"

#include <QBoxLayout>
#include <QGuiApplication>
#include <QRect>
#include <QScreen>
#include <QSplitter>
#include <QVBoxLayout>

namespace smarm::ui {

QRect pop_out_geometry(QSize content, const QRect& available) {
  const QSize wanted(std::max(640, content.width() * 2), std::max(420, content.height() * 2));
  const QSize room(available.width() * 9 / 10, available.height() * 9 / 10);
  const QSize size = wanted.boundedTo(room);
  QRect r(QPoint(0, 0), size);
  r.moveCenter(available.center());
  return r;
}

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
  // Twice as large as it was, within the screen it was on.
  const QScreen* screen = content->screen() ? content->screen() : QGuiApplication::primaryScreen();
  setGeometry(
      pop_out_geometry(size, screen ? screen->availableGeometry() : QRect(0, 0, 1280, 720)));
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
