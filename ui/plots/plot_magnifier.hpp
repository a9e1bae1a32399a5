// The live plots' mouse wheel: zooms a plot and says so.
#pragma once

#include <qwt_plot_magnifier.h>
#include <functional>

namespace smarm::ui {

/// Zooms the plot of `canvas` with the wheel, then calls `on_zoom` (the panel makes every
/// time plot follow, as a box zoom does).
class PlotMagnifier : public QwtPlotMagnifier {
 public:
  PlotMagnifier(QWidget* canvas, std::function<void()> on_zoom);

 protected:
  void rescale(double factor) override;

 private:
  std::function<void()> on_zoom_;
};

}  // namespace smarm::ui
