// A slider and a spin box showing one value with its unit; the slider can be logarithmic
// for ranges that span decades.
#pragma once

#include <QDoubleSpinBox>
#include <QSlider>
#include <QWidget>

class QLabel;

namespace smarm::ui {

/// A spin box that says why it refuses what is typed (Qt's own box just drops the
/// keystroke): a number outside its range ("1000 V is beyond 0 … 30 V"), a minus sign where
/// the range has no negative numbers, a letter. It says so in a tooltip at the box, where
/// the user is looking, and emits refused() for the panel's message line.
class RangeSpinBox : public QDoubleSpinBox {
  Q_OBJECT

 public:
  explicit RangeSpinBox(QWidget* parent = nullptr);
  QValidator::State validate(QString& text, int& pos) const override;
  /// Said after the range in a refusal: where a larger value can be set, e.g. "a scenario
  /// file may set up to 10000".
  void set_range_note(const QString& note) { range_note_ = note; }

 signals:
  void refused(const QString& reason) const;

 private:
  QString range_note_;
};

/// A slider whose handle moves a tenth as fast while Shift or Ctrl is held, for fine
/// settings on a short or logarithmic slider; the handle never jumps when the key is pressed
/// or released mid-drag.
class FineSlider : public QSlider {
  Q_OBJECT

 public:
  explicit FineSlider(Qt::Orientation orientation, QWidget* parent = nullptr);
  /// The factor a modified drag moves the handle by (0.1).
  static constexpr double kFineFactor = 0.1;

 protected:
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;

 private:
  /// Steps of the slider a pixel of the groove is worth.
  double steps_per_pixel() const;

  bool dragging_ = false;
  int anchor_px_ = 0;        ///< Where the mouse was when the drag (or its speed) began.
  double anchor_pos_ = 0.0;  ///< The slider's position then.
  double factor_ = 1.0;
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
  /// The range a file may set beyond the slider's span (the registry's table): a refusal
  /// names it, and a value shown from a file that lies outside the slider's span widens the
  /// slider and the box together, so they always share one range.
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

  /// Widens the slider and the box to take v (a value a file set), within the entry range.
  void widen_to(double v);

  QSlider* slider_;
  RangeSpinBox* spin_;
  double min_;
  double max_;
  double entry_min_;
  double entry_max_;
  bool log_;
};

}  // namespace smarm::ui
