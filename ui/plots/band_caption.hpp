// The caption under the time plots: which temperatures the temperature plot's bands span at the
// present stress, and what the time zones mark (or that there are none while comparing).
#pragma once

#include <QLabel>
#include <QString>

#include "core/model/safety_limits.hpp"
#include "core/model/transformation_temperatures.hpp"

class QResizeEvent;

namespace smarm::ui {

/// The caption as a label: at 100 % text whole and wrapped; at larger text one line cut with
/// "…" to the label's width and whole in its tooltip, so that its lines do not take the plots'
/// height.
class BandCaption : public QLabel {
 public:
  explicit BandCaption(QWidget* parent = nullptr);

  /// Says where the bands are (`at`, °C, shifted by the stress `sigma_MPa`) and, unless
  /// `comparing` (one run's zones would read as every run's), what the zones mark beyond
  /// `safety`.
  void describe(const TransformationTemperatures& at, double sigma_MPa, const SafetyLimits& safety,
                bool comparing);
  /// The text at `scale` (1 … 2.5) times kNotePt.
  void set_text_scale(double scale);
  /// The caption's whole text, however it is shown.
  const QString& whole_text() const { return text_; }

 protected:
  void resizeEvent(QResizeEvent* e) override;

 private:
  void show_text();

  QString text_;
  double text_scale_ = 1.0;
};

}  // namespace smarm::ui
