// The run's near-grazings (docs/model.md §10) on the time plots: a small amber triangle on the
// time axis of each time plot at each grazing's time, where the outcome of the run turned on a
// hair; the first plot's legend names the mark, and a tooltip over a mark says what it is.
#pragma once

#include <QObject>
#include <QString>
#include <vector>

class QwtPlot;

namespace smarm::ui {

class GrazingMarkItem;

class GrazingMarks : public QObject {
 public:
  /// Attaches a mark item to each of `plots` (the time plots, which must outlive it), with no
  /// grazing to mark yet.
  explicit GrazingMarks(const std::vector<QwtPlot*>& plots, QObject* parent = nullptr);
  ~GrazingMarks() override;

  /// The times of the run's near-grazings, s (as Simulator::grazings() lists them). Empty: no
  /// mark, and no legend entry. The plots show the change at their next replot.
  void set_times(std::vector<double> times_s);
  const std::vector<double>& times() const { return times_; }
  /// The triangles and their legend entry this much larger (the panel's text scale, 1 … 2.5).
  void set_text_scale(double scale);

  /// The tooltip over a mark at t_s: what it is and where the docs explain it.
  static QString tooltip(double t_s);

 protected:
  bool eventFilter(QObject* watched, QEvent* e) override;

 private:
  std::vector<QwtPlot*> plots_;
  std::vector<GrazingMarkItem*> items_;  ///< One per plot, owned by it.
  std::vector<double> times_;
  double scale_ = 1.0;
};

}  // namespace smarm::ui
