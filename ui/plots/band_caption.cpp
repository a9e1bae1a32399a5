#include "ui/plots/band_caption.hpp"

#include <QFont>
#include <QFontMetrics>
#include <algorithm>

#include "ui/plots/plot_style.hpp"

namespace smarm::ui {

BandCaption::BandCaption(QWidget* parent) : QLabel(parent) {
  setStyleSheet("color: #555; font-size: 8pt;");
  setMinimumWidth(40);  // cut to its width at large text, not the other way
}

void BandCaption::describe(const TransformationTemperatures& at, double sigma_MPa,
                           const SafetyLimits& safety, bool comparing) {
  const QString bands =
      QString(
          "Bands: austenite %1–%2 °C (orange), martensite %3–%4 °C (blue), shifted by σ = %5 "
          "MPa.")
          .arg(at.A_s_C, 0, 'f', 0)
          .arg(at.A_f_C, 0, 'f', 0)
          .arg(at.M_f_C, 0, 'f', 0)
          .arg(at.M_s_C, 0, 'f', 0)
          .arg(sigma_MPa, 0, 'f', 0);
  const QString zones =
      comparing ? QString(" No time zones while comparing: each would be one run's.")
                : QString(
                      " Red time zones: command beyond a voltage limit / T over %1 °C; purple: σ "
                      "over %2 MPa.")
                      .arg(safety.max_temperature_C, 0, 'f', 0)
                      .arg(safety.max_stress_MPa, 0, 'f', 0);
  text_ = bands + zones;
  show_text();
}

void BandCaption::set_text_scale(double scale) {
  text_scale_ = scale;
  QFont f = font();
  f.setPointSizeF(kNotePt * text_scale_);
  setFont(f);
  setStyleSheet("color: #555;");
  show_text();
}

void BandCaption::resizeEvent(QResizeEvent* e) {
  show_text();
  QLabel::resizeEvent(e);
}

void BandCaption::show_text() {
  const bool large = text_scale_ > 1.0;
  setWordWrap(!large);
  setToolTip(large ? text_ : QString());
  const QString shown =
      large ? fontMetrics().elidedText(text_, Qt::ElideRight, std::max(40, width() - 4)) : text_;
  if (text() != shown) setText(shown);
}

}  // namespace smarm::ui
