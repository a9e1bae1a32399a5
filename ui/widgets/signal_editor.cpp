#include "ui/widgets/signal_editor.hpp"

#include "ui/widgets/labeled_slider.hpp"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QSignalBlocker>

namespace smarm::ui {
namespace {

QString type_label(SignalType t) {
  switch (t) {
    case SignalType::constant:
      return "Constant";
    case SignalType::step:
      return "Step";
    case SignalType::sine:
      return "Sine";
    case SignalType::square:
      return "Square";
    case SignalType::triangle:
      return "Triangle";
    case SignalType::ramp:
      return "Ramp";
    case SignalType::chirp:
      return "Chirp (frequency sweep)";
    case SignalType::table:
      return "Table (from a scenario file)";
  }
  return {};
}

}  // namespace

SignalEditor::SignalEditor(const QString& unit, double value_min, double value_max, QWidget* parent)
    : QWidget(parent) {
  const QString u = unit == "deg" ? "°" : " V";
  form_ = new QFormLayout(this);
  form_->setContentsMargins(0, 0, 0, 0);
  form_->setVerticalSpacing(3);
  type_ = new QComboBox;
  for (SignalType t : kSignalTypes) type_->addItem(type_label(t), static_cast<int>(t));
  offset_ = make_spin_box(value_min, value_max, 2, u,
                          "The value the signal swings around (a step starts here)");
  amplitude_ = make_spin_box(-(value_max - value_min), value_max - value_min, 2, u,
                             "Half the swing (a step: its height)");
  period_ = make_spin_box(0.5, 3600.0, 1, " s", "Period of sine, square and triangle");
  start_ = make_spin_box(0.0, 1e6, 1, " s", "When the signal starts (the step's time)");
  rise_ =
      make_spin_box(0.1, 3600.0, 1, " s", "Time the ramp takes from offset to offset + amplitude");
  f0_ = make_spin_box(0.0, 10.0, 3, " Hz", "Chirp frequency at the start");
  f1_ = make_spin_box(0.0, 10.0, 3, " Hz", "Chirp frequency at the end of the sweep");
  sweep_ = make_spin_box(1.0, 3600.0, 0, " s", "Chirp sweep duration");
  table_note_ = new QLabel("A table's points come from a scenario file.");
  table_note_->setWordWrap(true);
  form_->addRow("Type", type_);
  form_->addRow("Offset", offset_);
  form_->addRow("Amplitude", amplitude_);
  form_->addRow("Period", period_);
  form_->addRow("Start", start_);
  form_->addRow("Rise time", rise_);
  form_->addRow("From", f0_);
  form_->addRow("To", f1_);
  form_->addRow("Sweep", sweep_);
  form_->addRow(table_note_);

  connect(type_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] {
    update_visibility();
    emit_changed();
  });
  for (QDoubleSpinBox* b : {offset_, amplitude_, period_, start_, rise_, f0_, f1_, sweep_}) {
    connect(b, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this] { emit_changed(); });
    const auto* label = qobject_cast<QLabel*>(form_->labelForField(b));
    connect(static_cast<RangeSpinBox*>(b), &RangeSpinBox::refused, this,
            [this, label](const QString& reason) {
              emit refused((label ? label->text() + ": " : QString()) + reason);
            });
  }
  set_spec_silently(spec_);
}

SignalSpec SignalEditor::spec() const {
  SignalSpec s = spec_;
  s.type = static_cast<SignalType>(type_->currentData().toInt());
  s.offset = offset_->value();
  s.amplitude = amplitude_->value();
  s.period_s = period_->value();
  s.start_s = start_->value();
  s.rise_time_s = rise_->value();
  s.start_frequency_Hz = f0_->value();
  s.end_frequency_Hz = f1_->value();
  s.sweep_time_s = sweep_->value();
  if (s.type == SignalType::table && s.points.empty()) s.points = {{0.0, s.offset}};
  return s;
}

void SignalEditor::set_spec_silently(const SignalSpec& spec) {
  spec_ = spec;
  const QSignalBlocker blocks[] = {
      QSignalBlocker(type_),   QSignalBlocker(offset_), QSignalBlocker(amplitude_),
      QSignalBlocker(period_), QSignalBlocker(start_),  QSignalBlocker(rise_),
      QSignalBlocker(f0_),     QSignalBlocker(f1_),     QSignalBlocker(sweep_)};
  type_->setCurrentIndex(type_->findData(static_cast<int>(spec.type)));
  offset_->setValue(spec.offset);
  amplitude_->setValue(spec.amplitude);
  period_->setValue(spec.period_s);
  start_->setValue(spec.start_s);
  rise_->setValue(spec.rise_time_s);
  f0_->setValue(spec.start_frequency_Hz);
  f1_->setValue(spec.end_frequency_Hz);
  sweep_->setValue(spec.sweep_time_s);
  update_visibility();
}

void SignalEditor::update_visibility() {
  const auto t = static_cast<SignalType>(type_->currentData().toInt());
  const bool periodic =
      t == SignalType::sine || t == SignalType::square || t == SignalType::triangle;
  auto show = [&](QWidget* w, bool on) {
    w->setVisible(on);
    if (QWidget* label = form_->labelForField(w)) label->setVisible(on);
  };
  show(amplitude_, t != SignalType::constant && t != SignalType::table);
  show(period_, periodic);
  show(start_, t != SignalType::constant);
  show(rise_, t == SignalType::ramp);
  show(f0_, t == SignalType::chirp);
  show(f1_, t == SignalType::chirp);
  show(sweep_, t == SignalType::chirp);
  table_note_->setVisible(t == SignalType::table && spec_.points.size() < 2);
}

void SignalEditor::emit_changed() { emit changed(spec()); }

}  // namespace smarm::ui
