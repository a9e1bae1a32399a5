#include "ui/control_dock.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QSignalBlocker>
#include <QVBoxLayout>
#include <numbers>

#include "core/units.hpp"
#include "ui/labeled_slider.hpp"
#include "ui/signal_editor.hpp"

namespace smarm::ui {
namespace {

constexpr double kDeg = units::kDegPerRad;

}  // namespace

ControlDock::ControlDock(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->setSpacing(6);

  // Controller.
  auto* ctrl = new QGroupBox("Controller");
  auto* cl = new QVBoxLayout(ctrl);
  cl->setSpacing(3);
  type_ = new QComboBox;
  type_->addItem("Adaptive (paper §3)", static_cast<int>(ControllerType::adaptive));
  type_->addItem("Open loop (voltage program)", static_cast<int>(ControllerType::open_loop));
  type_->setToolTip("Switching keeps the voltage continuous (β̂ starts at the present V)");
  cl->addWidget(type_);
  K_ = new LabeledSlider("K", "V s/rad", 0.1, 100.0, 2, true);
  K_->setToolTip("Gain on the filtered error r = ė + α e (u = β̂ + K r)");
  alpha_ = new LabeledSlider("α", "1/s", 0.05, 20.0, 2, true);
  alpha_->setToolTip("Filter gain in r = ė + α e");
  Gamma_ = new LabeledSlider("Γ", "rad/V", 0.01, 10.0, 3, true);
  Gamma_->setToolTip("Adaptation gain: dβ̂/dt = r / Γ (smaller Γ adapts faster)");
  cl->addWidget(K_);
  cl->addWidget(alpha_);
  cl->addWidget(Gamma_);
  auto* limits = new QFormLayout;
  limits->setVerticalSpacing(3);
  v_min_ = make_spin_box(0.0, 30.0, 2, " V", "Lower voltage limit");
  v_max_ = make_spin_box(0.0, 30.0, 2, " V", "Upper voltage limit (the paper uses 10 V)");
  limits->addRow("V min", v_min_);
  limits->addRow("V max", v_max_);
  cl->addLayout(limits);
  anti_windup_ = new QCheckBox("Anti-windup (back-calculation)");
  anti_windup_->setToolTip("Bleeds the saturation excess out of β̂; off in the paper");
  cl->addWidget(anti_windup_);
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
  rule_note->setStyleSheet("color: #555555; font-size: 9pt;");
  safe_T_ =
      make_spin_box(30.0, 1000.0, 0, " °C", "The wire and the temperature plot warn above this");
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

  connect(K_, &LabeledSlider::valueChanged, this, &ControlDock::send_gains);
  connect(alpha_, &LabeledSlider::valueChanged, this, &ControlDock::send_gains);
  connect(Gamma_, &LabeledSlider::valueChanged, this, &ControlDock::send_gains);
  connect(v_min_, qOverload<double>(&QDoubleSpinBox::valueChanged), this, &ControlDock::send_gains);
  connect(v_max_, qOverload<double>(&QDoubleSpinBox::valueChanged), this, &ControlDock::send_gains);
  connect(anti_windup_, &QCheckBox::toggled, this, &ControlDock::send_gains);
  connect(reference_, &SignalEditor::changed, this, &ControlDock::send_reference);
  connect(manual_, &QCheckBox::toggled, this, [this](bool on) {
    manual_value_->setEnabled(on);
    reference_->setEnabled(!on);
    if (on)
      manual_value_->set_value_silently(scenario_.reference ? scenario_.reference->offset : 30.0);
    send_reference();
  });
  connect(manual_value_, &LabeledSlider::valueChanged, this, &ControlDock::send_reference);
  connect(type_, qOverload<int>(&QComboBox::currentIndexChanged), this,
          &ControlDock::send_controller_type);
  connect(program_, &SignalEditor::changed, this, &ControlDock::send_controller_type);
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

void ControlDock::set_scenario_silently(const Scenario& s) {
  scenario_ = s;
  const ControllerParameters& g = s.controller.gains;
  K_->set_value_silently(g.K);
  alpha_->set_value_silently(g.alpha);
  Gamma_->set_value_silently(g.Gamma);
  const QSignalBlocker blocks[] = {QSignalBlocker(v_min_),       QSignalBlocker(v_max_),
                                   QSignalBlocker(anti_windup_), QSignalBlocker(type_),
                                   QSignalBlocker(ambient_),     QSignalBlocker(latent_),
                                   QSignalBlocker(stress_rule_)};
  v_min_->setValue(g.v_min_V);
  v_max_->setValue(g.v_max_V);
  anti_windup_->setChecked(g.anti_windup);
  type_->setCurrentIndex(type_->findData(static_cast<int>(s.controller.type)));
  if (s.reference && !manual_->isChecked()) reference_->set_spec_silently(*s.reference);
  program_->set_spec_silently(s.controller.voltage);
  ambient_->setValue(s.plant.T_amb_C);
  latent_->setChecked(s.plant.latent_heat);
  stress_rule_->setChecked(s.plant.branch_rule == BranchRule::shifted_temperature);
  update_mode_visibility();
}

void ControlDock::update_mode_visibility() {
  const bool open_loop = scenario_.controller.type == ControllerType::open_loop;
  program_box_->setVisible(open_loop);
  K_->setEnabled(!open_loop);
  alpha_->setEnabled(!open_loop);
  Gamma_->setEnabled(!open_loop);
  anti_windup_->setEnabled(!open_loop);
  reference_box_->setTitle(open_loop ? "Reference θ_d (shown only: open loop ignores it)"
                                     : "Reference θ_d");
}

void ControlDock::show_message(const QString& text) {
  message_->setText(text);
  message_->setVisible(!text.isEmpty());
}

void ControlDock::send_gains() {
  ControllerParameters g = scenario_.controller.gains;
  g.K = K_->value();
  g.alpha = alpha_->value();
  g.Gamma = Gamma_->value();
  g.v_min_V = v_min_->value();
  g.v_max_V = v_max_->value();
  g.anti_windup = anti_windup_->isChecked();
  if (const auto errors = validate(g); !errors.empty()) {
    show_message(QString::fromStdString(errors.front().field + ": " + errors.front().message +
                                        " — not applied"));
    return;
  }
  show_message({});
  scenario_.controller.gains = g;
  emit gains_changed(g);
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

void ControlDock::send_controller_type() {
  ControllerSettings c = scenario_.controller;
  c.type = static_cast<ControllerType>(type_->currentData().toInt());
  c.voltage = program_->spec();
  if (auto err = check(c.voltage)) {
    show_message("controller.voltage." + QString::fromStdString(*err) + " — not applied");
    return;
  }
  show_message({});
  scenario_.controller = c;
  update_mode_visibility();
  emit controller_changed(c);
}

}  // namespace smarm::ui
