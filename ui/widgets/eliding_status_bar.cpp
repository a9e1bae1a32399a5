#include "ui/widgets/eliding_status_bar.hpp"

#include <QPainter>
#include <QStyle>
#include <QStyleOption>
#include <algorithm>

namespace smarm::ui {

ElidingStatusBar::ElidingStatusBar(QWidget* parent) : QStatusBar(parent) {
  connect(this, &QStatusBar::messageChanged, this,
          [this](const QString& text) { setToolTip(text); });
}

QRect ElidingStatusBar::message_rect() const {
  // The readouts are the bar's visible child widgets that stay while a message shows (Qt hides
  // the others): the message ends where the leftmost of them begins.
  int right = width() - 6;
  for (const QObject* o : children()) {
    const auto* w = qobject_cast<const QWidget*>(o);
    if (w && w->isVisible() && !w->isWindow() && w->width() > 0) right = std::min(right, w->x());
  }
  return QRect(6, 0, std::max(0, right - 12), height());
}

QString ElidingStatusBar::shown_message() const {
  const QString message = currentMessage();
  if (message.isEmpty()) return {};
  return fontMetrics().elidedText(message, Qt::ElideRight, message_rect().width());
}

void ElidingStatusBar::paintEvent(QPaintEvent*) {
  // As QStatusBar paints itself, but with the message cut to its room.
  QPainter p(this);
  QStyleOption opt;
  opt.initFrom(this);
  style()->drawPrimitive(QStyle::PE_PanelStatusBar, &opt, &p, this);
  const QString text = shown_message();
  if (text.isEmpty()) return;
  p.setPen(palette().windowText().color());
  p.drawText(message_rect(), Qt::AlignLeading | Qt::AlignVCenter | Qt::TextSingleLine, text);
}

}  // namespace smarm::ui
