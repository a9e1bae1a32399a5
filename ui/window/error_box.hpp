// How the window tells the outcome of what it was asked to do.
#pragma once

#include <QStatusBar>
#include <QString>
#include <exception>

class QMainWindow;
class QWidget;

namespace smarm::ui {

/// Tells why in the status bar (for 10 s) and in a warning box titled `title`, not modal,
/// which adds that nothing was changed.
void show_error(QMainWindow* window, const QString& title, const QString& message);
/// A warning box over `parent`, not modal: `message`, and `what_next` under it.
void show_warning(QWidget* parent, const QString& title, const QString& message,
                  const QString& what_next);

/// Runs `f`, which returns what to tell in `bar` (for `shown_ms`) or throws std::exception
/// with the reason; false with that reason in `error` (when given) if it threw.
template <typename F>
bool reported(QStatusBar* bar, int shown_ms, QString* error, F&& f) {
  try {
    bar->showMessage(f(), shown_ms);
    return true;
  } catch (const std::exception& e) {
    if (error) *error = QString::fromUtf8(e.what());
    return false;
  }
}

}  // namespace smarm::ui
