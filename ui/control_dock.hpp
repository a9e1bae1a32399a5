// The controls a teacher changes while the arm moves: controller gains and limits, the
// reference (or the open-loop voltage program), a manual reference slider, ambient
// temperature, latent heat, and the safety limits. Each change is validated by the core
// and sent at once; a refused one shows why and is not sent.
#pragma once

#include <QWidget>

#include "core/scenario.hpp"
#include "ui/plot_panel.hpp"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QGroupBox;

namespace smarm::ui {

class LabeledSlider;
class SignalEditor;

class ControlDock : public QWidget {
  Q_OBJECT

 public:
  explicit ControlDock(QWidget* parent = nullptr);

  /// Shows what the simulation runs, without sending anything back.
  void set_scenario_silently(const Scenario& s);

  LabeledSlider* K_slider() const { return K_; }
  LabeledSlider* alpha_slider() const { return alpha_; }
  LabeledSlider* Gamma_slider() const { return Gamma_; }
  LabeledSlider* manual_slider() const { return manual_value_; }
  QCheckBox* manual_box() const { return manual_; }
  QCheckBox* stress_rule_box() const { return stress_rule_; }
  SignalEditor* reference_editor() const { return reference_; }
  QComboBox* controller_type_box() const { return type_; }
  QDoubleSpinBox* v_max_box() const { return v_max_; }
  QLabel* message_label() const { return message_; }

 signals:
  void gains_changed(const smarm::ControllerParameters& gains);
  void controller_changed(const smarm::ControllerSettings& controller);
  void reference_changed(const smarm::SignalSpec& reference);
  void ambient_changed(double T_amb_C);
  void latent_heat_changed(bool on);
  void branch_rule_changed(smarm::BranchRule rule);
  void safety_changed(const smarm::ui::SafetyLimits& limits);

 private:
  void send_gains();
  void send_reference();
  void send_controller_type();
  void show_message(const QString& text);
  void update_mode_visibility();

  Scenario scenario_;
  QComboBox* type_;
  LabeledSlider* K_;
  LabeledSlider* alpha_;
  LabeledSlider* Gamma_;
  QCheckBox* anti_windup_;
  QDoubleSpinBox* v_min_;
  QDoubleSpinBox* v_max_;
  QGroupBox* reference_box_;
  SignalEditor* reference_;
  QCheckBox* manual_;
  LabeledSlider* manual_value_;
  QGroupBox* program_box_;
  SignalEditor* program_;
  QDoubleSpinBox* ambient_;
  QCheckBox* latent_;
  QCheckBox* stress_rule_;
  QDoubleSpinBox* safe_T_;
  QDoubleSpinBox* safe_sigma_;
  QLabel* message_;
};

}  // namespace smarm::ui
