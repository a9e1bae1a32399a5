// A status bar whose message never runs under its permanent readouts (the time, the speed):
// Qt's own draws a long message across the whole bar ("Run past thet = 240.00 s"). The
// message is cut with "…" where the readouts begin, and its whole text is the bar's tooltip.
#pragma once

#include <QStatusBar>

namespace smarm::ui {

class ElidingStatusBar : public QStatusBar {
  Q_OBJECT

 public:
  explicit ElidingStatusBar(QWidget* parent = nullptr);

  /// Where the message is drawn: from the left edge to the first permanent readout.
  QRect message_rect() const;
  /// The message as drawn (cut to message_rect()), empty without a message.
  QString shown_message() const;

 protected:
  void paintEvent(QPaintEvent* e) override;
};

}  // namespace smarm::ui
