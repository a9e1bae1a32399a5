// The window's layout between launches (QSettings "layout/…"): its size and place, where its
// docks and toolbar are and how wide, and the sizes of its splitters (each known by its
// objectName); and a size and place fitted to the screen, which the remembered layout then
// replaces. View ▸ Show and the text size are remembered by set_presentation().
#pragma once

#include <initializer_list>

class QMainWindow;
class QRect;
class QSplitter;
class QWidget;

namespace smarm::ui {

/// Remembers the layout of `window` and of `splitters`.
void save_window_layout(const QMainWindow& window,
                        std::initializer_list<const QSplitter*> splitters);
/// Puts back the layout last remembered (nothing before the first time, or when it was
/// saved by a window of another layout version).
void restore_window_layout(QMainWindow& window, std::initializer_list<QSplitter*> splitters);
/// Sizes and places `window` inside `available` (a screen's available geometry): 1440×880 px
/// where there is room, else as much as fits with room for the window manager's frame,
/// centred; its minimum size never larger than that.
void fit_window(QWidget& window, const QRect& available);

}  // namespace smarm::ui
