// File ▸ Export figure: the plots as they are now (all, one, or the X–Y plot), or the whole
// run in a layout of the headless figures (stacked, the loops, both); its size and
// resolution; then where.
#pragma once

#include <QString>
#include <QWidget>
#include <optional>

#include "ui/plots/figure.hpp"

namespace smarm::ui {

struct FigureExport {
  QString path;
  FigureOptions options;
  /// The whole run in options.layout (the same pixels as `smarm run --layout … --size …`),
  /// instead of the plots as they are now.
  bool whole_run = false;
};

/// Asks; nothing when the user cancels. `suggested_name` is the file name offered.
std::optional<FigureExport> ask_figure_export(QWidget* parent, const QString& suggested_name);

}  // namespace smarm::ui
