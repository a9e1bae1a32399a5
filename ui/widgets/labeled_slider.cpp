#include "ui/widgets/labeled_slider.hpp"

#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <algorithm>
#include <cmath>

namespace smarm::ui {
namespace {
constexpr int kSteps = 1000;
}

QValidator::State RangeSpinBox::validate(QString& text, int& pos) const {
  const QValidator::State state = QDoubleSpinBox::validate(text, pos);
  if (state != QValidator::Invalid) return state;
  // A number, but outside the range? Then say so (a stray letter needs no explanation).
  QString number = text;
  if (!prefix().isEmpty() && number.startsWith(prefix())) number.remove(0, prefix().size());
  if (!suffix().isEmpty() && number.endsWith(suffix())) number.chop(suffix().size());
  bool ok = false;
  const double v = locale().toDouble(number.trimmed(), &ok);
  if (ok && (v < minimum() || v > maximum())) {
    const QString unit = suffix().trimmed();
    emit refused(QString("%1%2 is beyond %3 … %4%2")
                     .arg(number.trimmed(), unit.isEmpty() ? QString() : " " + unit)
                     .arg(locale().toString(minimum(), 'g', 6))
                     .arg(locale().toString(maximum(), 'g', 6)));
  }
  return state;
}

RangeSpinBox* make_spin_box(double min, double max, int decimals, const QString& suffix,
                            const QString& tooltip) {
  auto* b = new RangeSpinBox;
  b->setRange(min, max);
  b->setDecimals(decimals);
  b->setSuffix(suffix);
  b->setKeyboardTracking(false);
  b->setToolTip(tooltip);
  return b;
}

LabeledSlider::LabeledSlider(const QString& label, const QString& unit, double min, double max,
                             int decimals, bool logarithmic, QWidget* parent)
    : QWidget(parent), min_(min), max_(max), log_(logarithmic && min > 0.0) {
  auto* grid = new QGridLayout(this);
  grid->setContentsMargins(0, 0, 0, 0);
  grid->setHorizontalSpacing(6);
  grid->setVerticalSpacing(0);
  auto* name = new QLabel(label);
  name->setMinimumWidth(60);
  slider_ = new QSlider(Qt::Horizontal);
  slider_->setRange(0, kSteps);
  slider_->setToolTip(log_ ? QString("%1 … %2 %3, logarithmic").arg(min).arg(max).arg(unit)
                           : QString("%1 … %2 %3").arg(min).arg(max).arg(unit));
  spin_ = new RangeSpinBox;
  spin_->setRange(min, max);
  spin_->setDecimals(decimals);
  spin_->setSingleStep(log_ ? std::pow(10.0, std::floor(std::log10(min)) + 1) / 10.0
                            : (max - min) / 100.0);
  if (!unit.isEmpty()) spin_->setSuffix(" " + unit);
  spin_->setKeyboardTracking(false);
  spin_->setMinimumWidth(92);
  grid->addWidget(name, 0, 0);
  grid->addWidget(slider_, 0, 1);
  grid->addWidget(spin_, 0, 2);
  grid->setColumnStretch(1, 1);

  connect(slider_, &QSlider::valueChanged, this, [this](int pos) {
    const double v = from_slider(pos);
    {
      QSignalBlocker block(spin_);
      spin_->setValue(v);
    }
    emit valueChanged(spin_->value());
  });
  connect(spin_, &RangeSpinBox::refused, this,
          [this, label](const QString& reason) { emit refused(label + ": " + reason); });
  connect(spin_, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this](double v) {
    {
      QSignalBlocker block(slider_);
      slider_->setValue(to_slider(v));
    }
    emit valueChanged(v);
  });
}

int LabeledSlider::to_slider(double v) const {
  v = std::clamp(v, min_, max_);
  const double f = log_ ? std::log(v / min_) / std::log(max_ / min_) : (v - min_) / (max_ - min_);
  return static_cast<int>(std::lround(f * kSteps));
}

double LabeledSlider::from_slider(int pos) const {
  const double f = static_cast<double>(pos) / kSteps;
  return log_ ? min_ * std::pow(max_ / min_, f) : min_ + f * (max_ - min_);
}

double LabeledSlider::value() const { return spin_->value(); }

void LabeledSlider::set_value_silently(double v) {
  QSignalBlocker a(slider_);
  QSignalBlocker b(spin_);
  spin_->setValue(v);
  slider_->setValue(to_slider(v));
}

void LabeledSlider::set_value(double v) { spin_->setValue(v); }

void LabeledSlider::set_entry_range(double min, double max) {
  const QSignalBlocker block(spin_);
  spin_->setRange(std::min(min, min_), std::max(max, max_));
}

}  // namespace smarm::ui
