// How the window tells that something it was asked to do failed.
#pragma once

#include <QString>

class QMainWindow;

namespace smarm::ui {

/// Tells why in the status bar (for 10 s) and in a warning box titled `title`, not modal,
/// which adds that nothing was changed.
void show_error(QMainWindow* window, const QString& title, const QString& message);

}  // namespace smarm::ui
