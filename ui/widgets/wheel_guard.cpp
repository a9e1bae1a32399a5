#include "ui/widgets/wheel_guard.hpp"

#include <QAbstractScrollArea>
#include <QAbstractSlider>
#include <QAbstractSpinBox>
#include <QApplication>
#include <QChildEvent>
#include <QComboBox>
#include <QEvent>
#include <QWidget>

namespace smarm::ui {
namespace {

bool takes_values(const QObject* o) {
  return qobject_cast<const QComboBox*>(o) || qobject_cast<const QAbstractSpinBox*>(o) ||
         qobject_cast<const QAbstractSlider*>(o);
}

class WheelGuard : public QObject {
 public:
  explicit WheelGuard(QWidget* root) : QObject(root) { watch(root); }

  void watch(QObject* o) {
    auto* w = qobject_cast<QWidget*>(o);
    if (!w || w->property("smarm_wheel_guarded").toBool()) return;
    w->setProperty("smarm_wheel_guarded", true);
    w->installEventFilter(this);
    // Qt gives the focus to a control the wheel turns (Qt::WheelFocus) before any filter
    // sees the event: a click or Tab gives it instead.
    if (takes_values(w) && (w->focusPolicy() & Qt::WheelFocus) == Qt::WheelFocus)
      w->setFocusPolicy(Qt::StrongFocus);
    for (QObject* child : w->children()) watch(child);
  }

  bool eventFilter(QObject* watched, QEvent* e) override {
    if (e->type() == QEvent::ChildAdded) {
      watch(static_cast<QChildEvent*>(e)->child());
    } else if (e->type() == QEvent::Wheel && takes_values(watched)) {
      auto* w = static_cast<QWidget*>(watched);
      if (w->hasFocus()) return false;
      for (QWidget* p = w->parentWidget(); p; p = p->parentWidget()) {
        if (auto* area = qobject_cast<QAbstractScrollArea*>(p)) {
          QApplication::sendEvent(area->viewport(), e);
          break;
        }
      }
      return true;  // not the control's: the panel scrolled, or nothing happened
    }
    return false;
  }
};

}  // namespace

void guard_wheel(QWidget* root) { new WheelGuard(root); }

}  // namespace smarm::ui
