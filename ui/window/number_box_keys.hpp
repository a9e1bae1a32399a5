// Space and Esc in the number boxes of a window. Space runs and pauses even while a box has
// the focus (a number never has a space); Esc leaves the box, dropping what was typed.
#pragma once

#include <QObject>

class QAction;
class QWidget;

namespace smarm::ui {

class NumberBoxKeys : public QObject {
  Q_OBJECT

 public:
  /// Watches the application's keys (a box takes them before any shortcut) for the number
  /// boxes inside `window`; Space toggles `run`.
  NumberBoxKeys(QWidget* window, QAction* run);

 protected:
  bool eventFilter(QObject* watched, QEvent* e) override;

 private:
  QWidget* window_;
  QAction* run_;
};

}  // namespace smarm::ui
