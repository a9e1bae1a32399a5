#include "ui/window/presentation.hpp"

#include <QAction>
#include <QApplication>
#include <QEvent>
#include <QMainWindow>
#include <QSplitter>
#include <QTimer>
#include <algorithm>

#include "ui/plots/plot_panel.hpp"
#include "ui/scene/arm_view.hpp"
#include "ui/window/settings_dock.hpp"

namespace smarm::ui {
namespace {

// Raised with the window's docks (as window_layout.cpp's): a state of another layout is not
// applied.
constexpr int kStateVersion = 1;

// The application's font at 100 %: the first window keeps it on the application, so that a
// second window does not take a font already scaled for its base.
QFont base_font() {
  const char* key = "smarm_base_font";
  if (const QVariant kept = qApp->property(key); kept.isValid()) return kept.value<QFont>();
  const QFont f = QApplication::font();
  qApp->setProperty(key, f);
  return f;
}

// Lets every layout take the sizes the new font asks for before they are measured or set.
void settle_layouts() { QApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest); }

}  // namespace

Presentation::Presentation(Parts parts)
    : QObject(parts.window), parts_(std::move(parts)), base_font_(base_font()) {
  show_settings_ = new QAction("Show &settings", this);
  show_settings_->setCheckable(true);
  show_settings_->setChecked(true);
  show_settings_->setShortcut(QKeySequence(Qt::Key_F9));
  show_settings_->setToolTip(
      "The settings dock; at a large text size it collapses so that the plots and the 3D view "
      "have the width");
  connect(show_settings_, &QAction::triggered, this, [this](bool on) {
    user_chose_ = true;
    collapsed_ = false;
    parts_.settings->setVisible(on);
  });
  connect(parts_.settings, &QDockWidget::visibilityChanged, this,
          [this] { show_settings_->setChecked(!parts_.settings->isHidden()); });
  parts_.window->installEventFilter(this);
}

void Presentation::set_text_scale(double scale) {
  scale = std::clamp(scale, 1.0, 2.5);
  // Only a window on screen has a layout worth going back to (at start-up the size and the
  // docks are not placed yet).
  if (scale_ == 1.0 && scale != 1.0 && parts_.window->isVisible()) original_ = layout_now();
  scale_ = scale;
  user_chose_ = false;
  // The application's font, not the window's: menus, the pop-ups of combo boxes, dialogs and
  // tooltips are windows of their own, which do not inherit the window's font.
  QFont f = base_font_;
  f.setPointSizeF(base_font_.pointSizeF() * scale);
  QApplication::setFont(f);
  parts_.arm->set_text_scale(scale);
  parts_.plots->set_text_scale(scale);
  settle_layouts();
  parts_.settings->fit_width();  // measured at the new size
  settle_layouts();
  if (scale == 1.0) {
    collapsed_ = false;
    if (original_) {
      restore(*original_);
      original_.reset();
    } else {
      parts_.settings->show();
    }
    return;
  }
  reflow();
}

void Presentation::reflow() {
  const int window_w = parts_.window->width();
  const int dock_w =
      std::max(parts_.settings->minimumWidth(), parts_.settings->minimumSizeHint().width());
  const bool too_wide = dock_w > kMaxSettingsShare * window_w;
  if (too_wide && !parts_.settings->isHidden()) {
    parts_.settings->hide();
    collapsed_ = true;
  } else if (!too_wide && collapsed_) {
    parts_.settings->show();
    collapsed_ = false;
  }
  settle_layouts();
}

Presentation::Layout Presentation::layout_now() const {
  Layout l{parts_.window->saveState(kStateVersion),
           {},
           parts_.window->size(),
           parts_.settings->minimumWidth()};
  for (const QSplitter* s : parts_.splitters) l.splitters.push_back(s->saveState());
  return l;
}

void Presentation::restore(const Layout& l) {
  if (parts_.window->size() != l.size && !parts_.window->isMaximized() &&
      !parts_.window->isFullScreen()) {
    parts_.window->resize(l.size);
  }
  parts_.window->restoreState(l.state, kStateVersion);
  settle_layouts();
  // The dock's minimum as it was (a hidden dock keeps the one it had at the larger text),
  // then its width back.
  parts_.settings->setMinimumWidth(l.settings_minimum);
  parts_.window->restoreState(l.state, kStateVersion);
  settle_layouts();
  auto splitters = [this, l] {
    for (std::size_t i = 0; i < parts_.splitters.size() && i < l.splitters.size(); ++i) {
      parts_.splitters[i]->restoreState(l.splitters[i]);
    }
  };
  splitters();
  settle_layouts();
  // Again once the window has laid out its docks: a splitter still as wide as it was
  // without the dock would share the narrowing out by its stretch factors.
  QTimer::singleShot(0, this, splitters);
}

bool Presentation::eventFilter(QObject* watched, QEvent* e) {
  // A window resized at a large text size: the dock collapses or comes back with the room,
  // unless Show settings was chosen since.
  if (watched == parts_.window && e->type() == QEvent::Resize && scale_ > 1.0 && !user_chose_) {
    reflow();
  }
  return QObject::eventFilter(watched, e);
}

}  // namespace smarm::ui
