#include "ui/window/number_box_keys.hpp"

#include <QAbstractSpinBox>
#include <QAction>
#include <QApplication>
#include <QDoubleSpinBox>
#include <QKeyEvent>
#include <QSignalBlocker>

namespace smarm::ui {

NumberBoxKeys::NumberBoxKeys(QWidget* window, QAction* run)
    : QObject(window), window_(window), run_(run) {
  qApp->installEventFilter(this);
}

bool NumberBoxKeys::eventFilter(QObject* watched, QEvent* e) {
  if (e->type() == QEvent::KeyPress) {
    auto* key = static_cast<QKeyEvent*>(e);
    QAbstractSpinBox* box = nullptr;  // the key's receiver (the focus widget) or its box
    for (QWidget* w = qobject_cast<QWidget*>(watched); w && !box; w = w->parentWidget()) {
      box = qobject_cast<QAbstractSpinBox*>(w);
    }
    if (box && window_->isAncestorOf(box) && key->modifiers() == Qt::NoModifier) {
      if (key->key() == Qt::Key_Space) {
        run_->toggle();
        return true;
      }
      if (key->key() == Qt::Key_Escape) {
        if (auto* d = qobject_cast<QDoubleSpinBox*>(box)) {
          const QSignalBlocker block(d);
          d->setValue(d->value());  // the text back to the value it has
        }
        box->clearFocus();
        return true;
      }
    }
  }
  return QObject::eventFilter(watched, e);
}

}  // namespace smarm::ui
