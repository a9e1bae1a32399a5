#include "ui/window/widget_picture.hpp"

#include <QOpenGLWidget>
#include <QPainter>

namespace smarm::ui {

QImage picture_of(QWidget* widget, QOpenGLWidget* gl) {
  const qreal ratio = widget->devicePixelRatioF();
  QImage image(widget->size() * ratio, QImage::Format_ARGB32_Premultiplied);
  image.setDevicePixelRatio(ratio);
  image.fill(widget->palette().window().color());
  const bool with_gl = gl->isVisible() && (widget == gl || widget->isAncestorOf(gl));
  const QRect gl_rect(with_gl ? gl->mapTo(widget, QPoint(0, 0)) : QPoint(), gl->size());
  QRegion region(widget->rect());
  if (with_gl) region -= gl_rect;
  if (!region.isEmpty()) widget->render(&image, QPoint(), region);
  if (with_gl) {
    QPainter p(&image);
    p.drawImage(gl_rect, gl->grabFramebuffer());
  }
  return image;
}

}  // namespace smarm::ui
