// A text set larger or smaller than the rest (a title, a note) that still follows View ▸
// Text and line size. An explicit point size does not: the window's text scale changes the
// application's font, and a widget with a size of its own keeps it.
#pragma once

class QWidget;

namespace smarm::ui {

/// From now on, `widget`'s font is `factor` × the application's font, bold if `bold`, also
/// after the application's font changes.
void keep_font_relative(QWidget* widget, double factor, bool bold = false);

}  // namespace smarm::ui
