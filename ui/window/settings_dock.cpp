#include "ui/window/settings_dock.hpp"

#include <QEvent>
#include <QLayout>
#include <QScrollArea>
#include <QScrollBar>
#include <QStyle>
#include <QTabWidget>
#include <QTimer>
#include <algorithm>

#include "ui/panels/compare_dock.hpp"
#include "ui/panels/control_dock.hpp"
#include "ui/widgets/parameter_editor.hpp"

namespace smarm::ui {
namespace {

QScrollArea* scrolling(QWidget* w) {
  auto* scroll = new QScrollArea;
  scroll->setWidget(w);
  scroll->setWidgetResizable(true);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  return scroll;
}

// The scroll area a control sits in, if any.
QScrollArea* scroll_area_of(QWidget* control) {
  for (QWidget* p = control ? control->parentWidget() : nullptr; p; p = p->parentWidget()) {
    if (auto* area = qobject_cast<QScrollArea*>(p)) return area;
  }
  return nullptr;
}

}  // namespace

SettingsDock::SettingsDock(QWidget* parent)
    : QDockWidget("Settings", parent),
      controls_(new ControlDock),
      parameters_(new ParameterEditor),
      compare_(new CompareDock),
      tabs_(new QTabWidget) {
  setObjectName("settings");
  tabs_->addTab(scrolling(controls_), "Controls");
  tabs_->addTab(parameters_, "Plant parameters");
  tabs_->addTab(scrolling(compare_), "Compare");
  tabs_->setTabToolTip(2, "Two to four controllers side by side, with their metrics");
  setWidget(tabs_);
  setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
  connect(compare_, &CompareDock::width_changed, this, &SettingsDock::fit_width);
  fit_width();
}

void SettingsDock::show_tab(Tab tab) { tabs_->setCurrentIndex(static_cast<int>(tab)); }

void SettingsDock::scroll_to(QWidget* control) {
  kept_in_view_ = control;
  bring_into_view();
}

void SettingsDock::bring_into_view() {
  QScrollArea* area = scroll_area_of(kept_in_view_);
  if (!area) return;
  if (!area->property("smarm_keeps_in_view").toBool()) {
    // Sizes settle after the step that asked for the control (the lesson's text, the docks
    // sharing the window's height): each resize scrolls again, until the user scrolls.
    area->setProperty("smarm_keeps_in_view", true);
    area->viewport()->installEventFilter(this);
    area->widget()->installEventFilter(this);
    connect(area->verticalScrollBar(), &QScrollBar::actionTriggered, this,
            [this] { kept_in_view_ = nullptr; });
  }
  // Once the tab shown has its layout: before, the control has no place to scroll to.
  if (area->widget()->layout()) area->widget()->layout()->activate();
  // Vertically only: the tab does not scroll sideways (a wide control would shift it).
  const QPoint at = kept_in_view_->mapTo(area->widget(), QPoint(0, 0));
  area->ensureVisible(0, at.y() + kept_in_view_->height() / 2, 0, kept_in_view_->height() / 2 + 8);
}

bool SettingsDock::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() == QEvent::Resize && kept_in_view_ && !scroll_pending_) {
    // After the scroll area has taken the new size in (its range follows this event).
    scroll_pending_ = true;
    QTimer::singleShot(0, this, [this] {
      scroll_pending_ = false;
      bring_into_view();
    });
  }
  return QDockWidget::eventFilter(watched, event);
}

void SettingsDock::fit_width() {
  const int scrollbar = style()->pixelMetric(QStyle::PM_ScrollBarExtent);
  setMinimumWidth(std::max({330, controls_->minimumSizeHint().width() + scrollbar + 8,
                            compare_->minimumSizeHint().width() + scrollbar + 8}));
}

}  // namespace smarm::ui
