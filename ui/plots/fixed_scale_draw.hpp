// Tick labels every plot uses: fixed notation, as many decimals as the ticks need.
#pragma once

#include <qwt_scale_draw.h>

namespace smarm::ui {

/// Tick labels in fixed notation with the decimals the ticks need, the same on every tick of
/// the axis ("0.0 0.5 1.0"), whatever their size: Qwt's default writes 999,990 and then
/// 1e+06 on one axis, and 0.5 beside 1.
class FixedScaleDraw : public QwtScaleDraw {
 public:
  QwtText label(double v) const override;
};

}  // namespace smarm::ui
