// View ▸ Pop out a plot: a widget shown in a window of its own (to move to a second screen
// or enlarge on a projector) until that window closes, when it goes back where it was.
#pragma once

#include <QPointer>
#include <QWidget>

class QRect;

namespace smarm::ui {

/// Where a popped-out plot's window goes: twice the plot's size (at least 640×420, the point
/// of popping it out), within 90 % of the screen's available area `available` (a projector's
/// 1280×720 included), centred on it.
QRect pop_out_geometry(QSize content, const QRect& available);

class PopOutWindow : public QWidget {
  Q_OBJECT

 public:
  /// Takes `content` out of its place (a box layout or a splitter) into this window.
  PopOutWindow(QWidget* content, const QString& title);
  /// Puts the content back (if its place is still there; else it goes with the window).
  ~PopOutWindow() override;

  QWidget* content() const { return content_; }

 private:
  QPointer<QWidget> content_;
  QPointer<QWidget> home_;  ///< The parent it came from.
  int index_ = 0;           ///< Its place there.
  int stretch_ = 0;
};

}  // namespace smarm::ui
