// The look every plot shares, the live ones and the figures' (the X–Y plot of the window
// and the hysteresis figure's loops alike): canvas, grid, tick labels, axis titles, text
// sizes, and the items drawn on them (curves, limit lines, bands, legends, notes).
#pragma once

#include <QColor>
#include <QPen>
#include <QString>
#include <Qt>

class QWidget;
class QwtPlot;
class QwtPlotCurve;
class QwtPlotLegendItem;
class QwtPlotMarker;
class QwtPlotZoneItem;
class QwtText;

namespace smarm::ui {

/// Text sizes at text scale 1, points; presentation multiplies them (1 … 2.5).
inline constexpr double kTickPt = 8.5;   ///< Axis numbers.
inline constexpr double kTitlePt = 9.0;  ///< Axis titles.
inline constexpr double kNotePt = 8.0;   ///< Legends, line labels, notes on a plot.

/// A plot in the shared style: a white canvas in a 1 px box, a light grey grid, axis
/// numbers in fixed notation (FixedScaleDraw) at kTickPt, `x_title` and `y_title` at kTitlePt
/// (empty: none).
QwtPlot* make_plot(const QString& x_title, const QString& y_title, QWidget* parent = nullptr);

/// Sets an axis title at kTitlePt × text_scale, not bold; empty hides it.
void set_axis_title(QwtPlot* plot, int axis, const QString& text, double text_scale = 1.0);

/// Sets every text of `plot` to its size at `text_scale`: axis numbers and titles, legends,
/// the labels of its lines and marks.
void scale_plot_text(QwtPlot* plot, double text_scale);

/// Multiplies the width of every curve and marker line on `plot` by `ratio` (so lines grow
/// with the text and read from the back of a hall).
void scale_plot_lines(QwtPlot* plot, double ratio);

/// A curve as the live plots draw them: a SegmentCurve, antialiased, clipped to the canvas,
/// not attached to any plot (attach it after setting its legend attribute: a legend keeps an
/// entry for an item attached with it set).
QwtPlotCurve* make_curve(const QString& title, const QPen& pen);

/// A dashed horizontal line with its label above it, at the left, in `colour`; attached.
QwtPlotMarker* add_limit_line(QwtPlot* plot, QColor colour, const QString& label);

/// A filled band behind the curves (horizontal: a range of y; vertical: of x); attached.
QwtPlotZoneItem* add_band(QwtPlot* plot, QColor colour, Qt::Orientation orientation);

/// The legend inside the canvas (top right unless `where` says), on a translucent white box,
/// `columns` entries a row at most; attached.
QwtPlotLegendItem* add_legend(QwtPlot* plot, Qt::Alignment where = Qt::AlignTop | Qt::AlignRight,
                              int columns = 4);

/// Text written on a plot (a line's label, a note) at kNotePt in `colour`.
QwtText note_text(const QString& text, QColor colour);

}  // namespace smarm::ui
