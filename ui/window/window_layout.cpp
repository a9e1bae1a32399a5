#include "ui/window/window_layout.hpp"

#include <QMainWindow>
#include <QSettings>
#include <QSplitter>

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

}  // namespace smarm::ui
