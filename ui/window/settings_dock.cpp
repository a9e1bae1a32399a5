#include "ui/window/settings_dock.hpp"

#include <QLayout>
#include <QScrollArea>
#include <QStyle>
#include <QTabWidget>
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
  fit_width();
}

void SettingsDock::show_tab(Tab tab) { tabs_->setCurrentIndex(static_cast<int>(tab)); }

void SettingsDock::scroll_to(QWidget* control) {
  for (QWidget* p = control->parentWidget(); p; p = p->parentWidget()) {
    if (auto* area = qobject_cast<QScrollArea*>(p)) {
      // Once the tab shown has its layout: before, the control has no place to scroll to.
      if (area->widget()->layout()) area->widget()->layout()->activate();
      // Vertically only: the tab does not scroll sideways (a wide control would shift it).
      const QPoint at = control->mapTo(area->widget(), QPoint(0, 0));
      area->ensureVisible(0, at.y() + control->height() / 2, 0, control->height() / 2 + 8);
      return;
    }
  }
}

void SettingsDock::fit_width() {
  const int scrollbar = style()->pixelMetric(QStyle::PM_ScrollBarExtent);
  setMinimumWidth(std::max({330, controls_->minimumSizeHint().width() + scrollbar + 8,
                            compare_->minimumSizeHint().width() + scrollbar + 8}));
}

}  // namespace smarm::ui
