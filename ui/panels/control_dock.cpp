#include "ui/panels/control_dock.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <QVBoxLayout>
#include <cmath>

#include "ui/widgets/controller_editor.hpp"
#include "ui/widgets/labeled_slider.hpp"
#include "ui/widgets/relative_font.hpp"
#include "ui/widgets/signal_editor.hpp"
#include "ui/widgets/wheel_guard.hpp"

namespace smarm::ui {
ControlDock::ControlDock(QWidget* parent) : QWidget(parent) {
  guard_wheel(this);  // scrolling the panel never changes a setting
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->setSpacing(6);

  // Controller.
  auto* ctrl = new QGroupBox("Controller");
  auto* cl = new QVBoxLayout(ctrl);
  cl->setSpacing(3);
  controller_ = new ControllerEditor;
  cl->addWidget(controller_);
  auto* limits = new QFormLayout;
  limits->setVerticalSpacing(3);
  v_min_ =
      make_spin_box(0.0, 30.0, 2, " V", "Lower voltage limit of the actuator (actuator.v_min_V)");
  v_max_ =
      make_spin_box(0.0, 30.0, 2, " V",
                    "Upper voltage limit of the actuator (actuator.v_max_V; the paper uses 10 V)");
  anti_windup_time_ = make_spin_box(0.001, 100.0, 3, " s",
                                    "Tracking time T_t of a back-calculation anti-windup "
                                    "(actuator.anti_windup_time_s)");
  limits->addRow("V min", v_min_);
  limits->addRow("V max", v_max_);
  limits->addRow("Anti-windup T_t", anti_windup_time_);
  cl->addLayout(limits);
  layout->addWidget(ctrl);

  // Reference.
  reference_box_ = new QGroupBox("Reference θ_d");
  auto* rl = new QVBoxLayout(reference_box_);
  rl->setSpacing(3);
  reference_ = new SignalEditor("deg", -90.0, 180.0);
  rl->addWidget(reference_);
  manual_ = new QCheckBox("Manual: θ_d follows the slider");
  rl->addWidget(manual_);
  manual_value_ = new LabeledSlider("θ_d", "°", 0.0, 85.0, 1, false);
  manual_value_->setEnabled(false);
  rl->addWidget(manual_value_);
  layout->addWidget(reference_box_);

  // Open-loop program.
  program_box_ = new QGroupBox("Voltage program");
  auto* pl = new QVBoxLayout(program_box_);
  program_ = new SignalEditor("V", -10.0, 30.0);
  pl->addWidget(program_);
  layout->addWidget(program_box_);

  // Environment and safety.
  auto* env = new QGroupBox("Plant and safety");
  auto* el = new QFormLayout(env);
  el->setVerticalSpacing(3);
  ambient_ = make_spin_box(-40.0, 80.0, 1, " °C", "Ambient air temperature T_amb");
  latent_ = new QCheckBox("Latent heat (eq. 3–6)");
  latent_->setToolTip(
      "The transformation absorbs heat while austenite forms and releases it while martensite "
      "forms: m c_p dT/dt gains ΔH V_w dξ/dt");
  stress_rule_ = new QCheckBox("Branch by stress-shifted T");
  stress_rule_->setToolTip(
      "Off: the paper's rule, heating while dT/dt > 0. On: heating while T − σ/C rises, the "
      "physical driving force; unloading at constant T then forms austenite");
  auto* rule_note = new QLabel(
      "Off: the paper's rule, the sign of dT/dt. The paper's "
      "tracking depends on this choice.");
  rule_note->setWordWrap(true);
  rule_note->setStyleSheet("color: #555555;");
  keep_font_relative(rule_note, 0.9);
  safe_T_ = make_spin_box(30.0, 1000.0, 0, " °C",
                          "The wire and the temperature plot warn above this; a run on a rig "
                          "stops (0 V) when the wire it measures passes it");
  safe_T_->setObjectName("safe_temperature");
  safe_sigma_ = make_spin_box(1.0, 5000.0, 0, " MPa",
                              "The wire and the temperature plot warn above this stress");
  el->addRow("Ambient", ambient_);
  el->addRow(latent_);
  el->addRow(stress_rule_);
  el->addRow(rule_note);
  el->addRow("Safe T", safe_T_);
  el->addRow("Safe σ", safe_sigma_);
  layout->addWidget(env);

  message_ = new QLabel;
  message_->setWordWrap(true);
  message_->setStyleSheet("color: #b00000; font-weight: bold;");
  message_->setVisible(false);
  layout->addWidget(message_);
  layout->addStretch(1);

  connect(controller_, &ControllerEditor::changed, this,
          [this](const ControllerSettings& c) { send_controller(c); });
  connect(controller_, &ControllerEditor::refused, this,
          [this](const QString& m) { show_message(m + " — not applied"); });
  for (QDoubleSpinBox* box : {v_min_, v_max_, anti_windup_time_}) {
    connect(box, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
            &ControlDock::send_actuator);
  }
  connect(reference_, &SignalEditor::changed, this, &ControlDock::send_reference);
  // A number typed outside a box's range is refused with the range, not silently dropped.
  const std::pair<RangeSpinBox*, QString> boxes[] = {
      {v_min_, "V min"},     {v_max_, "V max"},   {anti_windup_time_, "Anti-windup T_t"},
      {ambient_, "Ambient"}, {safe_T_, "Safe T"}, {safe_sigma_, "Safe σ"}};
  for (const auto& [box, name] : boxes) {
    connect(box, &RangeSpinBox::refused, this, [this, name = name](const QString& r) {
      show_message(name + ": " + r + " — not applied");
    });
  }
  for (SignalEditor* e : {reference_, program_}) {
    connect(e, &SignalEditor::refused, this,
            [this](const QString& r) { show_message(r + " — not applied"); });
  }
  connect(manual_value_, &LabeledSlider::refused, this,
          [this](const QString& r) { show_message(r + " — not applied"); });
  connect(manual_, &QCheckBox::toggled, this, [this](bool on) {
    manual_value_->setEnabled(on);
    reference_->setEnabled(!on);
    // From θ_d as it is now, so that ticking Manual moves nothing.
    if (on) {
      manual_value_->set_value_silently(std::isfinite(live_reference_deg_) ? live_reference_deg_
                                        : scenario_.reference ? scenario_.reference->offset
                                                              : 30.0);
    }
    send_reference();
  });
  connect(manual_value_, &LabeledSlider::valueChanged, this, &ControlDock::send_reference);
  connect(program_, &SignalEditor::changed, this, &ControlDock::send_program);
  connect(ambient_, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
          &ControlDock::ambient_changed);
  connect(latent_, &QCheckBox::toggled, this, &ControlDock::latent_heat_changed);
  connect(stress_rule_, &QCheckBox::toggled, this, [this](bool on) {
    emit branch_rule_changed(on ? BranchRule::shifted_temperature : BranchRule::temperature);
  });
  auto send_safety = [this] {
    emit safety_changed(SafetyLimits{safe_T_->value(), safe_sigma_->value()});
  };
  connect(safe_T_, qOverload<double>(&QDoubleSpinBox::valueChanged), this, send_safety);
  connect(safe_sigma_, qOverload<double>(&QDoubleSpinBox::valueChanged), this, send_safety);

  const QSignalBlocker a(safe_T_), b(safe_sigma_);
  safe_T_->setValue(SafetyLimits{}.max_temperature_C);
  safe_sigma_->setValue(SafetyLimits{}.max_stress_MPa);
  set_scenario_silently(scenario_);
}

LabeledSlider* ControlDock::gain_slider(std::string_view key) const {
  return controller_->slider(key);
}

QComboBox* ControlDock::controller_type_box() const { return controller_->type_box(); }

void ControlDock::set_scenario_silently(const Scenario& s) {
  scenario_ = s;
  controller_->set_settings_silently(s.controller);
  const QSignalBlocker blocks[] = {
      QSignalBlocker(v_min_),   QSignalBlocker(v_max_),  QSignalBlocker(anti_windup_time_),
      QSignalBlocker(ambient_), QSignalBlocker(latent_), QSignalBlocker(stress_rule_)};
  v_min_->setValue(s.actuator.v_min_V);
  v_max_->setValue(s.actuator.v_max_V);
  anti_windup_time_->setValue(s.actuator.anti_windup_time_s);
  // Manual θ_d is a constant reference: it stays ticked while the simulation runs one (its
  // own echo, or an undo to another value, which the slider then shows).
  const bool manual =
      manual_->isChecked() && s.reference && s.reference->type == SignalType::constant;
  {
    const QSignalBlocker block_manual(manual_);
    manual_->setChecked(manual);
  }
  manual_value_->setEnabled(manual);
  reference_->setEnabled(!manual);
  if (manual) {
    // Not under the user's hand: an echo of an earlier position would pull it back.
    if (!manual_value_->slider()->isSliderDown()) {
      manual_value_->set_value_silently(s.reference->offset);
    }
  } else {
    // A scenario without a reference shows none: not the previous scenario's (the editor at
    // its defaults, the title saying so), until the user chooses one.
    reference_->set_spec_silently(s.reference ? *s.reference : SignalSpec{});
  }
  program_->set_spec_silently(s.controller.voltage);
  ambient_->setValue(s.plant.T_amb_C);
  latent_->setChecked(s.plant.latent_heat);
  stress_rule_->setChecked(s.plant.branch_rule == BranchRule::shifted_temperature);
  update_mode_visibility();
}

QWidget* ControlDock::highlight(const std::string& key) {
  if (highlighted_) highlighted_->setStyleSheet({});
  highlighted_ = nullptr;
  if (key.rfind("controller.", 0) == 0) {
    highlighted_ = controller_->slider(key.substr(11));
    if (!highlighted_) highlighted_ = controller_->flag_box(key.substr(11));
    if (!highlighted_) highlighted_ = controller_->choice_box(key.substr(11));
  } else if (key == "actuator.v_max_V") {
    highlighted_ = v_max_;
  } else if (key == "actuator.v_min_V") {
    highlighted_ = v_min_;
  } else if (key == "plant.T_amb_C") {
    highlighted_ = ambient_;
  } else if (key == "plant.latent_heat") {
    highlighted_ = latent_;
  } else if (key == "reference" || key.rfind("reference.", 0) == 0) {
    highlighted_ = reference_box_;
  }
  if (highlighted_) {
    // The frame on the control itself, not on the spin boxes and sliders inside it.
    if (highlighted_->objectName().isEmpty()) highlighted_->setObjectName("highlighted");
    highlighted_->setAttribute(Qt::WA_StyledBackground, true);
    highlighted_->setStyleSheet(QString("#%1 { border: 3px solid #f0a000; border-radius: 4px; "
                                        "background: #fff4d0; }")
                                    .arg(highlighted_->objectName()));
  }
  return highlighted_;
}

void ControlDock::update_mode_visibility() {
  const ControllerKind* kind = find_controller_kind(scenario_.controller.type);
  program_box_->setVisible(kind->has_program);
  const QString label = QString::fromUtf8(kind->label.data(), int(kind->label.size())).toLower();
  if (!scenario_.reference) {
    reference_box_->setTitle(kind->needs_reference
                                 ? QString("Reference θ_d: none in this scenario (set one here)")
                                 : "Reference θ_d: none (" + label + " needs none)");
  } else {
    reference_box_->setTitle(kind->needs_reference
                                 ? QString("Reference θ_d")
                                 : "Reference θ_d (shown only: " + label + " ignores it)");
  }
}

void ControlDock::show_message(const QString& text) {
  message_->setText(text);
  message_->setVisible(!text.isEmpty());
}

void ControlDock::send_actuator() {
  ActuatorSettings a = scenario_.actuator;
  a.v_min_V = v_min_->value();
  a.v_max_V = v_max_->value();
  a.anti_windup_time_s = anti_windup_time_->value();
  if (const auto err = check(a)) {
    show_message(
        QString::fromStdString("actuator." + err->key + ": " + err->message + " — not applied"));
    return;
  }
  show_message({});
  scenario_.actuator = a;
  emit actuator_changed(a);
}

void ControlDock::send_reference() {
  SignalSpec r;
  if (manual_->isChecked()) {
    r.type = SignalType::constant;
    r.offset = manual_value_->value();
  } else {
    r = reference_->spec();
  }
  if (auto err = check(r)) {
    show_message("reference." + QString::fromStdString(*err) + " — not applied");
    return;
  }
  show_message({});
  scenario_.reference = r;
  emit reference_changed(r);
}

void ControlDock::send_controller(ControllerSettings c) {
  c.voltage = scenario_.controller.voltage;
  show_message({});
  scenario_.controller = c;
  update_mode_visibility();
  emit controller_changed(c);
}

void ControlDock::send_program() {
  ControllerSettings c = scenario_.controller;
  c.voltage = program_->spec();
  if (auto err = check(c.voltage)) {
    show_message("controller.voltage." + QString::fromStdString(*err) + " — not applied");
    return;
  }
  show_message({});
  scenario_.controller = c;
  emit controller_changed(c);
}

}  // namespace smarm::ui
