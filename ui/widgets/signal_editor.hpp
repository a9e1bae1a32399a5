// Edits one signal (a reference in degrees or a voltage program in volts): its type and the
// numbers that type uses; the others are hidden.
#pragma once

#include <QWidget>

#include "core/control/signal.hpp"

class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;

namespace smarm::ui {

class SignalEditor : public QWidget {
  Q_OBJECT

 public:
  /// `unit` is "deg" or "V"; the ranges follow it.
  SignalEditor(const QString& unit, double value_min, double value_max, QWidget* parent = nullptr);

  SignalSpec spec() const;
  void set_spec_silently(const SignalSpec& spec);
  QComboBox* type_box() const { return type_; }
  QDoubleSpinBox* period_box() const { return period_; }

 signals:
  void changed(const smarm::SignalSpec& spec);
  /// A typed value was refused: "Period: 5000 s is beyond 0.5 … 3600 s".
  void refused(const QString& reason);

 private:
  void update_visibility();
  void emit_changed();

  SignalSpec spec_;
  QComboBox* type_;
  QFormLayout* form_;
  QDoubleSpinBox* offset_;
  QDoubleSpinBox* amplitude_;
  QDoubleSpinBox* period_;
  QDoubleSpinBox* start_;
  QDoubleSpinBox* rise_;
  QDoubleSpinBox* f0_;
  QDoubleSpinBox* f1_;
  QDoubleSpinBox* sweep_;
  QLabel* table_note_;
};

}  // namespace smarm::ui
