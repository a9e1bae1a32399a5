#include "ui/widgets/controller_editor.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFormLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "ui/widgets/labeled_slider.hpp"
#include "ui/widgets/spacing_accents.hpp"

namespace smarm::ui {

ControllerEditor::ControllerEditor(bool with_program_kinds, QWidget* parent)
    : QWidget(parent), settings_(default_controller_settings(kDefaultControllerKind)) {
  layout_ = new QVBoxLayout(this);
  layout_->setContentsMargins(0, 0, 0, 0);
  layout_->setSpacing(3);
  type_ = new QComboBox;
  for (const ControllerKind& k : controller_kinds()) {
    if (k.has_program && !with_program_kinds) continue;
    type_->addItem(QString::fromUtf8(k.label.data(), static_cast<int>(k.label.size())),
                   QString::fromUtf8(k.type.data(), static_cast<int>(k.type.size())));
  }
  type_->setToolTip(
      "Switching keeps the voltage continuous: the new law's state starts where its first "
      "command is the voltage applied now");
  layout_->addWidget(type_);
  connect(type_, qOverload<int>(&QComboBox::currentIndexChanged), this,
          &ControllerEditor::on_type_chosen);
  rebuild();
}

LabeledSlider* ControllerEditor::slider(std::string_view key) const {
  const auto it = widgets_.find(key);
  return it == widgets_.end() ? nullptr : qobject_cast<LabeledSlider*>(it->second);
}

QCheckBox* ControllerEditor::flag_box(std::string_view key) const {
  const auto it = widgets_.find(key);
  return it == widgets_.end() ? nullptr : qobject_cast<QCheckBox*>(it->second);
}

QComboBox* ControllerEditor::choice_box(std::string_view key) const {
  const auto it = widgets_.find(key);
  return it == widgets_.end() ? nullptr : qobject_cast<QComboBox*>(it->second);
}

void ControllerEditor::set_settings_silently(const ControllerSettings& c) {
  const bool same_kind = c.type == settings_.type && params_;
  settings_ = c;
  remembered_[c.type] = c;
  {
    const QSignalBlocker block(type_);
    type_->setCurrentIndex(type_->findData(QString::fromStdString(c.type)));
  }
  if (!same_kind) {
    rebuild();
    return;
  }
  for (const auto& [key, value] : c.params) {
    if (auto* s = slider(key)) s->set_value_silently(value);
    if (auto* b = flag_box(key)) {
      const QSignalBlocker block(b);
      b->setChecked(value != 0.0);
    }
    if (auto* box = choice_box(key)) {
      const QSignalBlocker block(box);
      box->setCurrentIndex(static_cast<int>(value));
    }
  }
}

void ControllerEditor::fit_spin_widths() {
  // One width for the kind's spin boxes, so the sliders line up.
  int spin_width = 0;
  for (const auto& [key, w] : widgets_) {
    if (auto* s = qobject_cast<LabeledSlider*>(w)) {
      s->spin_box()->setMinimumWidth(0);
      s->spin_box()->setMaximumWidth(QWIDGETSIZE_MAX);
      spin_width = std::max(spin_width, s->spin_box()->sizeHint().width());
    }
  }
  for (const auto& [key, w] : widgets_) {
    if (auto* s = qobject_cast<LabeledSlider*>(w)) s->spin_box()->setFixedWidth(spin_width);
  }
}

void ControllerEditor::changeEvent(QEvent* e) {
  QWidget::changeEvent(e);
  if (e->type() == QEvent::FontChange) fit_spin_widths();  // presentation's larger text
}

void ControllerEditor::rebuild() {
  widgets_.clear();
  delete params_;
  params_ = new QWidget;
  auto* pl = new QVBoxLayout(params_);
  pl->setContentsMargins(0, 0, 0, 0);
  pl->setSpacing(3);
  const ControllerKind* kind = find_controller_kind(settings_.type);
  QFormLayout* form = nullptr;  // choices: a label and a list
  for (const ControllerParam& p : kind->params) {
    const QString key = QString::fromUtf8(p.key.data(), static_cast<int>(p.key.size()));
    const QString symbol = QString::fromUtf8(p.symbol.data(), static_cast<int>(p.symbol.size()));
    const QString tip = QString::fromUtf8(p.tooltip.data(), static_cast<int>(p.tooltip.size())) +
                        " (scenario key controller." + key + ")";
    const double value = settings_[p.key];
    const std::string k(p.key);
    switch (p.kind) {
      case ParamKind::number: {
        auto* s = new LabeledSlider(symbol, QString::fromUtf8(p.unit.data(), int(p.unit.size())),
                                    p.slider_min, p.slider_max, p.decimals, p.log_scale);
        // Typed values may go beyond the slider's span, as far as the table allows.
        s->set_entry_range(p.min_exclusive ? p.min + std::pow(10.0, -p.decimals) : p.min, p.max);
        s->setToolTip(tip);
        s->set_value_silently(value);
        connect(s, &LabeledSlider::valueChanged, this, [this, k](double v) { on_param(k, v); });
        connect(s, &LabeledSlider::refused, this, &ControllerEditor::refused);
        pl->addWidget(s);
        widgets_[k] = s;
        break;
      }
      case ParamKind::flag: {
        auto* b = new QCheckBox(spacing_accents(symbol));  // "Projection of βˆ": the hat shown
        b->setToolTip(tip);
        b->setChecked(value != 0.0);
        connect(b, &QCheckBox::toggled, this, [this, k](bool on) { on_param(k, on ? 1.0 : 0.0); });
        pl->addWidget(b);
        widgets_[k] = b;
        break;
      }
      case ParamKind::choice: {
        auto* box = new QComboBox;
        for (const auto c : p.choices) {
          QString label = QString::fromUtf8(c.data(), static_cast<int>(c.size()));
          box->addItem(label.replace('_', ' '));
        }
        box->setToolTip(tip);
        box->setCurrentIndex(static_cast<int>(value));
        connect(box, qOverload<int>(&QComboBox::currentIndexChanged), this,
                [this, k](int i) { on_param(k, i); });
        if (!form) {
          form = new QFormLayout;
          form->setVerticalSpacing(3);
          pl->addLayout(form);
        }
        form->addRow(symbol, box);
        widgets_[k] = box;
        break;
      }
    }
  }
  fit_spin_widths();
  if (kind->params.empty()) {
    auto* none =
        new QLabel(kind->has_program ? "No gains: the voltage follows its program" : "No gains");
    none->setStyleSheet("color: #555555;");
    pl->addWidget(none);
  }
  layout_->addWidget(params_);
}

void ControllerEditor::on_type_chosen() {
  const std::string type = type_->currentData().toString().toStdString();
  if (type == settings_.type) return;
  remembered_[settings_.type] = settings_;
  ControllerSettings next =
      remembered_.contains(type) ? remembered_[type] : default_controller_settings(type);
  next.voltage = settings_.voltage;  // the program is the scenario's, whichever law runs
  settings_ = next;
  rebuild();
  emit changed(settings_);
}

void ControllerEditor::on_param(std::string_view key, double value) {
  ControllerSettings next = settings_;
  next.set(key, value);
  if (const auto err = check(next)) {
    emit refused(QString::fromStdString("controller." + err->key + ": " + err->message));
    return;
  }
  settings_ = next;
  remembered_[settings_.type] = settings_;
  emit changed(settings_);
}

}  // namespace smarm::ui
