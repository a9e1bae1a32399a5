#include "ui/window/window_layout.hpp"

#include <QMainWindow>
#include <QSettings>
#include <QSplitter>
#include <algorithm>

namespace smarm::ui {
namespace {

// Raised when the docks or toolbars change: a state saved by another layout is not applied.
constexpr int kLayoutVersion = 1;

QString splitter_key(const QSplitter* s) { return "layout/splitter/" + s->objectName(); }

}  // namespace

void save_window_layout(const QMainWindow& window,
                        std::initializer_list<const QSplitter*> splitters) {
  QSettings settings;
  settings.setValue("layout/geometry", window.saveGeometry());
  settings.setValue("layout/state", window.saveState(kLayoutVersion));
  for (const QSplitter* s : splitters) settings.setValue(splitter_key(s), s->saveState());
}

void restore_window_layout(QMainWindow& window, std::initializer_list<QSplitter*> splitters) {
  const QSettings settings;
  if (const QByteArray g = settings.value("layout/geometry").toByteArray(); !g.isEmpty()) {
    window.restoreGeometry(g);
  }
  if (const QByteArray s = settings.value("layout/state").toByteArray(); !s.isEmpty()) {
    window.restoreState(s, kLayoutVersion);
  }
  for (QSplitter* s : splitters) {
    if (const QByteArray state = settings.value(splitter_key(s)).toByteArray(); !state.isEmpty()) {
      s->restoreState(state);
    }
  }
}

void fit_window(QWidget& window, const QRect& available) {
  // 1440×880 where there is room; else the screen's available area, on it, with room for the
  // window manager's frame and title bar (not known before the window is shown).
  const QSize frame(16, 40);
  const QSize size(std::min(1440, available.width() - frame.width()),
                   std::min(880, available.height() - frame.height()));
  window.setMinimumSize(std::min(window.minimumSizeHint().width(), size.width()),
                        std::min(window.minimumSizeHint().height(), size.height()));
  window.resize(size);
  window.move(available.topLeft() + QPoint((available.width() - size.width()) / 2,
                                           (available.height() - size.height()) / 2));
}

}  // namespace smarm::ui
