// Pictures of the window's parts, for the screenshot and for recordings.
#pragma once

#include <QImage>

class QOpenGLWidget;
class QWidget;

namespace smarm::ui {

/// `widget` as it is on screen, at its device pixel ratio, with the OpenGL view `gl` (when
/// it is `widget` or inside it, and visible) taken from its framebuffer: painted as a widget
/// it would render its scene a second time and lack what it paints over it. Runs no event
/// loop: a recording grabs from a timer, and an event handled inside the grab (the Stop
/// click) would change the recording under it. Headless callers let the window settle first.
QImage picture_of(QWidget* widget, QOpenGLWidget* gl);

}  // namespace smarm::ui
