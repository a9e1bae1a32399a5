#include "ui/widgets/labeled_slider.hpp"

#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QLabel>
#include <QMouseEvent>
#include <QSignalBlocker>
#include <QSlider>
#include <QStyle>
#include <QStyleOptionSlider>
#include <QToolTip>
#include <algorithm>
#include <cmath>

namespace smarm::ui {
namespace {
constexpr int kSteps = 1000;
}

RangeSpinBox::RangeSpinBox(QWidget* parent) : QDoubleSpinBox(parent) {
  // Where the user is looking: at the box, not only in the panel's message line.
  connect(this, &RangeSpinBox::refused, this, [this](const QString& reason) {
    QToolTip::showText(mapToGlobal(QPoint(0, height())), reason, this, rect(), 6000);
  });
}

QValidator::State RangeSpinBox::validate(QString& text, int& pos) const {
  const QValidator::State state = QDoubleSpinBox::validate(text, pos);
  if (state != QValidator::Invalid) return state;
  QString number = text;
  if (!prefix().isEmpty() && number.startsWith(prefix())) number.remove(0, prefix().size());
  if (!suffix().isEmpty() && number.endsWith(suffix())) number.chop(suffix().size());
  number = number.trimmed();
  const QString unit = suffix().trimmed();
  const QString with_unit = unit.isEmpty() ? QString() : " " + unit;
  const QString range = QString("%1 … %2%3")
                            .arg(locale().toString(minimum(), 'g', 6))
                            .arg(locale().toString(maximum(), 'g', 6))
                            .arg(with_unit);
  bool ok = false;
  const double v = locale().toDouble(number, &ok);
  QString reason;
  if (ok && (v < minimum() || v > maximum())) {
    reason = QString("%1%2 is beyond %3").arg(number, with_unit, range);
  } else if (minimum() >= 0.0 &&
             (number.startsWith('-') || number.startsWith(locale().negativeSign()))) {
    reason = QString("cannot be negative: %1").arg(range);
  } else if (std::any_of(number.begin(), number.end(), [](QChar c) { return c.isLetter(); }) ||
             std::any_of(number.begin(), number.end(), [](QChar c) { return c.isPunct(); })) {
    reason = QString("“%1” is not a number: %2").arg(number, range);
  }
  if (!reason.isEmpty()) {
    if (!range_note_.isEmpty()) reason += " (" + range_note_ + ")";
    emit refused(reason);
  }
  return state;
}

FineSlider::FineSlider(Qt::Orientation orientation, QWidget* parent)
    : QSlider(orientation, parent) {}

double FineSlider::steps_per_pixel() const {
  QStyleOptionSlider opt;
  initStyleOption(&opt);
  const QRect groove =
      style()->subControlRect(QStyle::CC_Slider, &opt, QStyle::SC_SliderGroove, this);
  const QRect handle =
      style()->subControlRect(QStyle::CC_Slider, &opt, QStyle::SC_SliderHandle, this);
  const int span = orientation() == Qt::Horizontal ? groove.width() - handle.width()
                                                   : groove.height() - handle.height();
  return static_cast<double>(maximum() - minimum()) / std::max(1, span);
}

void FineSlider::mousePressEvent(QMouseEvent* e) {
  QSlider::mousePressEvent(e);
  if (!isSliderDown()) return;  // a click on the groove pages, as any slider does
  dragging_ = true;
  anchor_px_ = orientation() == Qt::Horizontal ? e->pos().x() : -e->pos().y();
  anchor_pos_ = sliderPosition();
  factor_ = (e->modifiers() & (Qt::ShiftModifier | Qt::ControlModifier)) ? kFineFactor : 1.0;
}

void FineSlider::mouseMoveEvent(QMouseEvent* e) {
  if (!dragging_) {
    QSlider::mouseMoveEvent(e);
    return;
  }
  const int px = orientation() == Qt::Horizontal ? e->pos().x() : -e->pos().y();
  const double factor =
      (e->modifiers() & (Qt::ShiftModifier | Qt::ControlModifier)) ? kFineFactor : 1.0;
  if (factor != factor_) {
    // The speed changes from here: re-anchor, so that the handle does not jump.
    anchor_px_ = px;
    anchor_pos_ = sliderPosition();
    factor_ = factor;
  }
  const double pos = anchor_pos_ + (px - anchor_px_) * steps_per_pixel() * factor_;
  setSliderPosition(static_cast<int>(std::lround(
      std::clamp(pos, static_cast<double>(minimum()), static_cast<double>(maximum())))));
  e->accept();
}

void FineSlider::mouseReleaseEvent(QMouseEvent* e) {
  dragging_ = false;
  QSlider::mouseReleaseEvent(e);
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
    : QWidget(parent),
      min_(min),
      max_(max),
      entry_min_(min),
      entry_max_(max),
      log_(logarithmic && min > 0.0) {
  auto* grid = new QGridLayout(this);
  grid->setContentsMargins(0, 0, 0, 0);
  grid->setHorizontalSpacing(6);
  grid->setVerticalSpacing(0);
  auto* name = new QLabel(label);
  name->setMinimumWidth(60);
  slider_ = new FineSlider(Qt::Horizontal);
  slider_->setRange(0, kSteps);
  slider_->setToolTip((log_ ? QString("%1 … %2 %3, logarithmic").arg(min).arg(max).arg(unit)
                            : QString("%1 … %2 %3").arg(min).arg(max).arg(unit)) +
                      "; hold Shift while dragging for fine steps");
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

void LabeledSlider::widen_to(double v) {
  if (!std::isfinite(v) || (v >= min_ && v <= max_)) return;
  if (v < min_ && v >= entry_min_ && (!log_ || v > 0.0)) min_ = v;
  if (v > max_ && v <= entry_max_) max_ = v;
  QSignalBlocker block(spin_);
  spin_->setRange(min_, max_);
}

void LabeledSlider::set_value_silently(double v) {
  widen_to(v);
  QSignalBlocker a(slider_);
  QSignalBlocker b(spin_);
  spin_->setValue(v);
  slider_->setValue(to_slider(v));
}

void LabeledSlider::set_value(double v) {
  widen_to(v);
  spin_->setValue(v);
}

void LabeledSlider::set_entry_range(double min, double max) {
  entry_min_ = std::min(min, min_);
  entry_max_ = std::max(max, max_);
  if (entry_min_ < min_ || entry_max_ > max_) {
    spin_->set_range_note(QString("the slider's range; a scenario file may set %1 … %2")
                              .arg(entry_min_, 0, 'g', 6)
                              .arg(entry_max_, 0, 'g', 6));
  }
}

}  // namespace smarm::ui
