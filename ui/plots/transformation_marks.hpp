// The transformation temperatures marked on a ξ–T plot, the live one and the figure's.
#pragma once

#include <array>

#include "core/model/transformation_temperatures.hpp"

class QwtPlot;
class QwtPlotMarker;

namespace smarm::ui {

/// Dashed vertical lines at A_s and A_f (orange) and M_s and M_f (blue), each labelled at
/// the top, outside its pair; owned by the plot they are attached to.
class TransformationMarks {
 public:
  /// Attaches the four lines to `plot`, hidden until placed.
  explicit TransformationMarks(QwtPlot* plot);

  /// Puts A_s and A_f where `heating` has them and M_s and M_f where `cooling` does (the
  /// stress may differ: the figure shifts each pair by the stress it transformed at), °C.
  void place(const TransformationTemperatures& heating, const TransformationTemperatures& cooling);
  void set_visible(bool visible);

 private:
  std::array<QwtPlotMarker*, 4> lines_{};  ///< A_s, A_f, M_s, M_f.
};

}  // namespace smarm::ui
