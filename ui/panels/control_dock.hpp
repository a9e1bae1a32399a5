// The controls a teacher changes while the arm moves: the controller and its gains (from
// the registry, through a ControllerEditor), the actuator's limits, the
// reference (or the open-loop voltage program), a manual reference slider, ambient
// temperature, latent heat, and the safety limits. Each change is validated by the core
// and sent at once; a refused one shows why and is not sent.
#pragma once

#include <QWidget>
#include <limits>

#include "core/model/safety_limits.hpp"
#include "core/scenario/scenario.hpp"
#include "ui/widgets/labeled_slider.hpp"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QGroupBox;

namespace smarm::ui {

class ControllerEditor;
class LabeledSlider;
class SignalEditor;
class RangeSpinBox;

class ControlDock : public QWidget {
  Q_OBJECT

 public:
  explicit ControlDock(QWidget* parent = nullptr);

  /// Shows what the simulation runs, without sending anything back. Manual θ_d stays ticked
  /// only while the reference is a constant (its slider then shows it); any other reference
  /// unticks it and shows in the reference editor.
  void set_scenario_silently(const Scenario& s);
  /// θ_d now, deg (NaN without one): where ticking Manual starts the slider.
  void set_live_reference(double theta_ref_deg) { live_reference_deg_ = theta_ref_deg; }

  ControllerEditor* controller_editor() const { return controller_; }
  /// The slider of a numeric parameter of the shown controller ("K", "lambda", …), or nullptr.
  LabeledSlider* gain_slider(std::string_view key) const;
  LabeledSlider* manual_slider() const { return manual_value_; }
  QCheckBox* manual_box() const { return manual_; }
  QCheckBox* stress_rule_box() const { return stress_rule_; }
  SignalEditor* reference_editor() const { return reference_; }
  QComboBox* controller_type_box() const;
  QDoubleSpinBox* v_max_box() const { return v_max_; }
  QDoubleSpinBox* anti_windup_time_box() const { return anti_windup_time_; }
  QLabel* message_label() const { return message_; }
  /// Marks the control of a scenario key ("controller.K", "actuator.v_max_V",
  /// "plant.T_amb_C", "plant.latent_heat", "reference") with a frame; empty: none. Returns
  /// the control marked (nullptr when the key has none here).
  QWidget* highlight(const std::string& key);
  QWidget* highlighted() const { return highlighted_; }

 signals:
  /// The kind, a gain or the voltage program changed (checked).
  void controller_changed(const smarm::ControllerSettings& controller);
  void actuator_changed(const smarm::ActuatorSettings& actuator);
  void reference_changed(const smarm::SignalSpec& reference);
  void ambient_changed(double T_amb_C);
  void latent_heat_changed(bool on);
  void branch_rule_changed(smarm::BranchRule rule);
  void safety_changed(const smarm::SafetyLimits& limits);

 private:
  void send_actuator();
  void send_reference();
  void send_controller(ControllerSettings c);
  void send_program();
  void show_message(const QString& text);
  void update_mode_visibility();

  Scenario scenario_;
  double live_reference_deg_ = std::numeric_limits<double>::quiet_NaN();
  ControllerEditor* controller_;
  RangeSpinBox* v_min_;
  RangeSpinBox* v_max_;
  RangeSpinBox* anti_windup_time_;
  QGroupBox* reference_box_;
  SignalEditor* reference_;
  QCheckBox* manual_;
  LabeledSlider* manual_value_;
  QGroupBox* program_box_;
  SignalEditor* program_;
  RangeSpinBox* ambient_;
  QCheckBox* latent_;
  QCheckBox* stress_rule_;
  RangeSpinBox* safe_T_;
  RangeSpinBox* safe_sigma_;
  QLabel* message_;
  QWidget* highlighted_ = nullptr;
};

}  // namespace smarm::ui
