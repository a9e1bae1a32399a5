// A slider and a spin box showing one value with its unit; the slider can be logarithmic
// for ranges that span decades.
#pragma once

#include <QDoubleSpinBox>
#include <QWidget>

class QSlider;
class QLabel;

namespace smarm::ui {

/// A spin box that says why it refuses a number typed outside its range (Qt's own box just
/// ignores the keystroke): `refused("1000 V is beyond 0 … 30 V")`.
class RangeSpinBox : public QDoubleSpinBox {
  Q_OBJECT

 public:
  using QDoubleSpinBox::QDoubleSpinBox;
  QValidator::State validate(QString& text, int& pos) const override;

 signals:
  void refused(const QString& reason) const;
};

/// A spin box for a number with its unit, that reports only finished edits.
RangeSpinBox* make_spin_box(double min, double max, int decimals, const QString& suffix,
                            const QString& tooltip);

class LabeledSlider : public QWidget {
  Q_OBJECT

 public:
  LabeledSlider(const QString& label, const QString& unit, double min, double max, int decimals,
                bool logarithmic, QWidget* parent = nullptr);

  double value() const;
  /// Sets without emitting valueChanged (for showing what the simulation has).
  void set_value_silently(double v);
  void set_value(double v);  ///< Emits valueChanged, as a user would.
  /// Lets the spin box take values in [min, max], beyond the slider's span (the slider then
  /// sits at its end).
  void set_entry_range(double min, double max);
  QSlider* slider() const { return slider_; }
  QDoubleSpinBox* spin_box() const { return spin_; }

 signals:
  void valueChanged(double value);
  /// A typed value was refused: "K: 1e5 V s/rad is beyond 0 … 1e4 V s/rad".
  void refused(const QString& reason);

 private:
  int to_slider(double v) const;
  double from_slider(int pos) const;

  QSlider* slider_;
  RangeSpinBox* spin_;
  double min_;
  double max_;
  bool log_;
};

}  // namespace smarm::ui
