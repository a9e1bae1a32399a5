#include "ui/window/menu_table.hpp"

#include <QAction>
#include <QActionGroup>
#include <QMenu>
#include <QMenuBar>
#include <QSettings>
#include <QSignalBlocker>

namespace smarm::ui {
namespace {

QAction* share(const MenuItem& row) {
  if (!row.shortcut.isEmpty()) row.shared->setShortcut(row.shortcut);
  if (!row.tip.isEmpty()) row.shared->setToolTip(row.tip);
  return row.shared;
}

void fill(QMenu* menu, const MenuItem& row) {
  menu->setToolTipsVisible(row.tips_shown);
  if (row.keep_menu) *row.keep_menu = menu;
  add_items(menu, row.items);
  if (row.choice) {
    auto* group = new QActionGroup(menu);  // exclusive
    for (QAction* a : menu->actions()) {
      if (a->isCheckable()) group->addAction(a);
    }
    *row.choice = group;
  }
}

}  // namespace

QAction* make_action(QObject* parent, const MenuItem& row) {
  auto* a = new QAction(row.icon, row.text, parent);
  a->setShortcut(row.shortcut);
  if (!row.tip.isEmpty()) a->setToolTip(row.tip);
  a->setStatusTip(row.status_tip);
  a->setData(row.data);
  a->setCheckable(row.checkable || row.toggled);
  a->setChecked(row.checked);
  if (row.triggered) QObject::connect(a, &QAction::triggered, a, [f = row.triggered] { f(); });
  if (!row.remembered.isEmpty()) {
    QObject::connect(a, &QAction::toggled, a,
                     [key = row.remembered](bool on) { QSettings().setValue(key, on); });
  }
  if (row.toggled) QObject::connect(a, &QAction::toggled, a, row.toggled);
  if (!row.remembered.isEmpty()) {
    const bool on = QSettings().value(row.remembered, row.checked).toBool();
    {
      const QSignalBlocker block(a);
      a->setChecked(on);
    }
    if (row.toggled) row.toggled(on);
  }
  if (row.keep) *row.keep = a;
  return a;
}

void add_items(QMenu* menu, const std::vector<MenuItem>& items) {
  for (const MenuItem& row : items) {
    if (!row.items.empty() || row.keep_menu) {
      fill(menu->addMenu(row.text), row);
    } else if (row.shared) {
      menu->addAction(share(row));
    } else if (row.text.isEmpty()) {
      menu->addSeparator();
    } else {
      menu->addAction(make_action(menu, row));
    }
  }
}

void add_menus(QMenuBar* bar, const std::vector<MenuItem>& menus) {
  for (const MenuItem& row : menus) fill(bar->addMenu(row.text), row);
}

}  // namespace smarm::ui
