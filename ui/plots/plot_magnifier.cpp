#include "ui/plots/plot_magnifier.hpp"

#include <utility>

namespace smarm::ui {

PlotMagnifier::PlotMagnifier(QWidget* canvas, std::function<void()> on_zoom)
    : QwtPlotMagnifier(canvas), on_zoom_(std::move(on_zoom)) {}

void PlotMagnifier::rescale(double factor) {
  QwtPlotMagnifier::rescale(factor);
  on_zoom_();
}

}  // namespace smarm::ui
