// File ▸ Export figure: which plot (the stacked time plots, one of them, or the X–Y plot),
// its size and resolution, then where.
#pragma once

#include <QString>
#include <QWidget>
#include <optional>

#include "ui/figure.hpp"

namespace smarm::ui {

struct FigureExport {
  QString path;
  FigureOptions options;
};

/// Asks; nothing when the user cancels. `suggested_name` is the file name offered.
std::optional<FigureExport> ask_figure_export(QWidget* parent, const QString& suggested_name);

}  // namespace smarm::ui
