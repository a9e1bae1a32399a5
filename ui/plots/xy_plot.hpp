// The live X–Y plot of the hysteresis (θ against V, or ξ against T) with its two choices.
#pragma once

#include <QColor>
#include <QRectF>
#include <QWidget>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "core/model/transformation_temperatures.hpp"
#include "core/sim/run_history.hpp"
#include "ui/plots/direction_arrows.hpp"
#include "ui/plots/history_series.hpp"

class QComboBox;
class QwtPlot;
class QwtPlotCurve;
class QwtPlotMarker;

namespace smarm::ui {

class TransformationMarks;

/// What the X–Y plot shows.
enum class XYMode { theta_vs_voltage, xi_vs_temperature };

/// The sample fields a mode plots against each other.
struct XYFields {
  double Sample::*x;
  double Sample::*y;
};
XYFields xy_fields(XYMode mode);

/// The X–Y plot under two choices (what it shows; over the whole run or the time plots'
/// visible range): the live run's curve with arrows in its direction of travel, the present
/// sample as a red dot, and on ξ–T the transformation temperatures at the present stress.
/// Other runs (RunOverlay) add their curves to plot(). Its axes fit what it draws.
class XYPlot : public QWidget {
  Q_OBJECT

 public:
  explicit XYPlot(const RunHistory* history, QWidget* parent = nullptr);
  ~XYPlot() override;

  QwtPlot* plot() const { return plot_; }
  XYMode mode() const { return mode_; }
  /// Plots `mode`'s fields with its axis titles and y range; the choice follows silently.
  void set_mode(XYMode mode);
  /// The axis titles at `text_scale`, each the short one ("θ (°)") where the long one does not
  /// fit along its axis.
  void fit_titles(double text_scale);
  /// The angle's or ξ's own axis (before the run has data for it) at its 15° or 0.25 step,
  /// or a coarser one where the plot is too short for that many numbers at its font.
  void fit_y_step();
  bool whole_run() const { return whole_run_; }
  /// The choice follows silently; the span itself is the caller's set_range().
  void set_whole_run(bool whole);
  /// The live curve in `colour` (a comparison's), or its own blue; 1.3 px × text_scale.
  void set_colour(std::optional<QColor> colour, double text_scale);
  /// The arrows as drawn now.
  std::vector<DirectionArrow> arrows() const;

  /// Draws samples [begin, end) of the history.
  void set_range(std::size_t begin, std::size_t end, const HistorySeries::Budget& budget);
  /// The red dot at `now`; none without a sample.
  void mark_present(const Sample* now);
  /// The transformation temperatures `at` (shown on ξ–T only).
  void mark_transformation(const TransformationTemperatures& at);
  /// Fits the axes to the live curve and `others` (the other runs' curves' bounds; an
  /// invalid one is left out), with a margin: x always, y on θ–V (ξ keeps 0 … 1). Without
  /// data x spans `voltage_V` on θ–V and 0 … T_top_C on ξ–T.
  void fit_axes(const std::vector<QRectF>& others, std::pair<double, double> voltage_V,
                double T_top_C);

 signals:
  /// The user chose what to show, or over which span.
  void mode_chosen(XYMode mode);
  void whole_run_chosen(bool whole);

 private:
  const RunHistory* history_;
  XYMode mode_ = XYMode::theta_vs_voltage;
  double text_scale_ = 1.0;
  bool y_by_data_ = false;  ///< The y axis spans the data (θ–V with data), not the mode's own.
  bool whole_run_ = true;
  QComboBox* choice_ = nullptr;
  QComboBox* span_ = nullptr;
  QwtPlot* plot_ = nullptr;
  QwtPlotCurve* curve_ = nullptr;
  HistorySeries* series_ = nullptr;  ///< Owned by curve_.
  DirectionArrows* arrows_ = nullptr;
  QwtPlotMarker* now_ = nullptr;
  std::unique_ptr<TransformationMarks> marks_;
};

}  // namespace smarm::ui
