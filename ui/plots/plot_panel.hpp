// The live plots: the stacked time plots of time_plot_specs() (angle, voltage, temperature,
// martensite fraction) on one time axis, and an X–Y plot of the hysteresis (θ against V, or
// ξ against T).
#pragma once

#include <QColor>
#include <QPointer>
#include <QString>
#include <QWidget>
#include <memory>
#include <optional>
#include <vector>

#include "core/io/changes.hpp"
#include "core/model/safety_limits.hpp"
#include "core/scenario/scenario.hpp"
#include "core/sim/run_history.hpp"
#include "ui/plots/direction_arrows.hpp"
#include "ui/plots/history_series.hpp"
#include "ui/plots/plot_specs.hpp"
#include "ui/plots/xy_plot.hpp"

class QwtPlot;
class QwtPlotCurve;
class QwtPlotMarker;
class QwtPlotZoneItem;
class QwtPlotZoomer;

namespace smarm::ui {

class BandCaption;
class GrazingMarks;
class RunOverlay;
class TimeZones;

/// The time plots and the X–Y plot of one run (the window's, or a figure's), with the runs
/// drawn over it: pinned overlays and the other runs of a comparison (RunOverlay).
class PlotPanel : public QWidget {
  Q_OBJECT

 public:
  /// plot(kXYPlot) is the X–Y plot; plot(i) for i ≥ 0 the i-th time plot.
  static constexpr int kXYPlot = -1;
  using XYMode = ui::XYMode;

  PlotPanel(const RunHistory* history, QWidget* parent = nullptr);
  ~PlotPanel() override;

  /// Redraws from the history (call after appending samples).
  void refresh();
  /// Curves decimated for a figure (a fixed 1000 buckets, which a reader can zoom into)
  /// instead of for the screen (about a bucket a pixel column); refreshes.
  void set_figure_resolution(bool on);
  /// Limits, transformation temperatures and stop angles come from the scenario.
  void set_scenario(const Scenario& scenario);
  void set_safety_limits(const SafetyLimits& limits);
  const SafetyLimits& safety_limits() const { return safety_; }

  void set_window_s(double seconds);
  double window_s() const { return window_s_; }
  void set_whole_run(bool whole);
  /// While paused the time axis stops scrolling (zooming or panning pauses it too).
  void set_scrolling_paused(bool paused);
  bool scrolling_paused() const { return paused_; }
  void set_xy_mode(XYMode mode);
  /// The X–Y plot over the whole run (the default: every cycle of a loop), or over the
  /// time plots' visible range.
  void set_xy_whole_run(bool whole);
  bool xy_whole_run() const;

  /// A cursor at t_s (scrubbing, replay): the time axis ends there and every plot marks it.
  /// nullopt: follow the live end.
  void set_cursor(std::optional<double> t_s);
  std::optional<double> cursor() const { return cursor_; }
  /// The time range the plots show now, s.
  std::pair<double, double> visible_range() const;

  /// The run's live changes: a dashed vertical line on every time plot, labelled ("K 10 → 5")
  /// on the angle plot.
  void set_markers(const std::vector<ChangeMarker>& markers);
  /// Presentation: the axes' numbers and titles, the legends and the notes this much larger
  /// (1 … 2.5).
  void set_text_scale(double scale);
  double text_scale() const { return text_scale_; }
  const std::vector<ChangeMarker>& markers() const { return markers_; }
  /// The run's near-grazings (docs/model.md §10, Simulator::grazings()): an amber triangle on
  /// the time axis of every time plot at each time, s (GrazingMarks). Empty: none.
  void set_grazings(std::vector<double> times_s);
  const std::vector<double>& grazings() const;

  /// Pins a run as a faded overlay (at most kMaxOverlays; the oldest goes).
  void add_overlay(std::shared_ptr<const RunHistory> run, const QString& label);
  void clear_overlays();
  std::size_t overlay_count() const { return overlays_.size(); }
  static constexpr std::size_t kMaxOverlays = 3;

  /// One run of a comparison: drawn in its own colour (the first curve of every time plot,
  /// and on the X–Y plot), live as its history grows.
  struct ComparedTrace {
    std::shared_ptr<const RunHistory> run;
    QString label;
    QColor colour;
    bool on_xy = true;  ///< Also on the X–Y plot (not a difference of two runs: no loop).
  };
  /// Compare mode: the panel's own run is drawn in `primary_colour` under `primary_label`
  /// (its other curves but θ_d hidden), `others` beside it. Empty `others`: back to one run.
  void set_compared(const QString& primary_label, const QColor& primary_colour,
                    std::vector<ComparedTrace> others);
  std::size_t compared_count() const { return compared_.size(); }

  QwtPlot* plot(int index) const;
  /// The X–Y plot's direction arrows: where (data coordinates), which way on screen (a unit
  /// vector in pixels, y down) and the time of the sample they point from.
  using Arrow = DirectionArrow;
  std::vector<Arrow> xy_arrows() const;
  /// Presentation: only time plot `index` (nullopt: all of them), with the time axis under
  /// it. Double-clicking a time plot toggles it.
  void set_enlarged(std::optional<std::size_t> index);
  std::optional<std::size_t> enlarged() const { return enlarged_; }
  /// Shows plot(index) (kXYPlot: the X–Y plot with its choices) in a window of its own,
  /// twice its size; closing that window puts it back. Again for a plot popped out: raises
  /// its window.
  QWidget* pop_out(int index);
  /// The plot's window when it is popped out, else nullptr.
  QWidget* popped_out(int index) const;
  /// Closes every pop-out window (the plots go back).
  void close_pop_outs();
  /// What the cursor reads on time plot `plot` at t: its curves' values at the sample
  /// nearest t, with units ("θ = 30.12°,  θ_d = 30.00°"); empty outside the run.
  QString values_at(std::size_t plot, double t_s) const;
  std::size_t time_plot_count() const { return plots_.size(); }
  /// The X–Y plot with its choices: a widget apart from the panel, which the window places
  /// elsewhere.
  QWidget* xy_widget() const { return xy_; }
  /// Points in the angle plot's θ curve now (for tests).
  std::size_t plotted_points() const;

 signals:
  void scrolling_paused_changed(bool paused);
  void enlarged_changed(std::optional<std::size_t> index);

 protected:
  bool eventFilter(QObject* watched, QEvent* e) override;

 private:
  void build_time_plots();
  void add_time_plot(std::size_t i, const PlotSpec& spec);
  void add_decorations(std::size_t i, const PlotSpec& spec);
  void add_mouse(std::size_t i, const PlotSpec& spec);
  std::vector<QwtPlot*> every_plot() const;
  HistorySeries::Budget budget(const QwtPlot* plot) const;
  // refresh(), by concern:
  std::pair<double, double> time_window() const;
  void decimate(std::size_t i0, std::size_t i1, double t0_s, double t1_s);
  double temperature_top() const;
  void apply_y_ranges(double T_top);
  void mark_transformation();
  void update_zones(std::size_t i0, std::size_t i1);
  void update_cursor_lines();
  void update_xy(double T_top);
  // Compare mode's look of the panel's own run:
  void restyle_own_run(const QString& primary_label, const std::optional<QColor>& primary);
  void arrange_time_plots();
  void fit_axis_title(std::size_t i);
  void inspect(QwtPlot* source);

  const RunHistory* history_;
  Scenario scenario_;
  SafetyLimits safety_;
  double window_s_ = 60.0;
  bool whole_run_ = false;
  bool paused_ = false;

  std::vector<QwtPlot*> plots_;  ///< The time plots, in spec order.
  struct TimeCurve {
    std::size_t plot;
    const CurveSpec* spec;
    QwtPlotCurve* curve;
    HistorySeries* series;
  };
  std::vector<TimeCurve> curves_;
  struct Decorations {  // per time plot, where its spec asks for them
    QwtPlotMarker* v_min_line = nullptr;
    QwtPlotMarker* v_max_line = nullptr;
    QwtPlotMarker* T_limit_line = nullptr;
    QwtPlotZoneItem* austenite_band = nullptr;
    QwtPlotZoneItem* martensite_band = nullptr;
  };
  std::vector<Decorations> decorations_;
  std::vector<QwtPlotZoomer*> zoomers_;
  XYPlot* xy_ = nullptr;            ///< Placed by the window, apart from the time plots.
  BandCaption* caption_ = nullptr;  ///< Under the time plots.
  std::unique_ptr<TimeZones> zones_;
  std::optional<double> cursor_;
  std::vector<QwtPlotMarker*> cursor_lines_;
  std::vector<ChangeMarker> markers_;
  std::vector<QwtPlotMarker*> marker_lines_;
  std::unique_ptr<GrazingMarks> grazing_marks_;
  double text_scale_ = 1.0;
  double last_T_top_ = 200.0;   ///< The temperature axis's top at the last refresh, °C.
  bool refit_pending_ = false;  ///< A canvas was resized: the axes fit it once laid out.
  bool figure_resolution_ = false;
  std::optional<std::size_t> enlarged_;
  std::vector<QPointer<QWidget>> pop_outs_;            ///< Per plot (the last: the X–Y plot).
  std::vector<std::unique_ptr<RunOverlay>> overlays_;  ///< Pinned runs, oldest first.
  std::vector<std::unique_ptr<RunOverlay>> compared_;  ///< The other runs of a comparison.
};

}  // namespace smarm::ui
