// What the 3D view paints over the scene: the readouts (top left), the colour bar of the
// wire's temperature (right), the names of the parts beside them and the notes and warnings
// (bottom left). It is laid out at the text scale in a view that many times smaller, so that
// nothing covers anything else: the readouts never lose a line under the colour bar, a part's
// name goes where it covers neither the readouts, the bar, a banner nor another name (or is
// left out), a banner wraps instead of cutting its text.
#pragma once

#include <QFont>
#include <QPointF>
#include <QRect>
#include <QSize>
#include <QString>
#include <QStringList>
#include <utility>
#include <vector>

#include "ui/scene/arm_state.hpp"

class QPainter;

namespace smarm::ui {

/// The strip along the right edge the colour bar, its numbers and its title take, px at text
/// scale 1 (the scene is framed left of it).
inline constexpr int kColourBarStripPx = 66;

/// A part's name: where the part is (the view's pixels) and where the name would go first.
struct PartLabel {
  QPointF anchor;
  QString text;
  QPointF offset;  ///< From the anchor to the text's baseline start, px at text scale 1.
};

/// Everything the overlay shows.
struct OverlayContent {
  ArmState state;
  double cold_C = 25.0;  ///< The colour bar's range, °C.
  double hot_C = 200.0;
  double max_temperature_C = 150.0;  ///< The safe limit, marked on the bar.
  QStringList notes;                 ///< Blue banners ("Saturated at 10.0 V: …").
  QStringList warnings;              ///< Red banners, under the notes.
  std::vector<PartLabel> parts;      ///< Empty: no names.
};

/// Where each thing of the overlay was drawn, in the view's pixels.
struct OverlayLayout {
  QRect readouts;
  QRect colour_bar;  ///< With its numbers, title and the temperature's pointer.
  /// Where the arm may go, clear of the readouts, the bar and a two-line note: below the
  /// readouts and beside them (the camera takes the one that shows the arm larger).
  QRect arm_below;
  QRect arm_beside;
  std::vector<std::pair<QRect, QString>> labels;   ///< The parts' names shown.
  std::vector<std::pair<QRect, QString>> banners;  ///< Notes and warnings, whole text.
};

/// Paints the overlay on a view of `size` px with `font`'s family at `text_scale` (1 … 2.5)
/// and says where everything went.
OverlayLayout paint_arm_overlay(QPainter& p, QSize size, double text_scale, const QFont& font,
                                const OverlayContent& content);

}  // namespace smarm::ui
