// Actions and menus as data: a row says what an action shows and what it does, and one
// function makes the actions of a table (MuJoCo's simulate describes its panels as tables of
// the same kind). A table reads as the menu it makes, entry by entry.
#pragma once

#include <QIcon>
#include <QKeySequence>
#include <QString>
#include <QVariant>
#include <functional>
#include <vector>

class QAction;
class QActionGroup;
class QMenu;
class QMenuBar;
class QObject;

namespace smarm::ui {

/// One entry of a menu: an action, a separator (no text, no shared action) or a submenu (a
/// row with items, or one kept to be filled later). A menu of the menu bar is a submenu row.
struct MenuItem {
  QString text = {};           ///< With its & mnemonic.
  QKeySequence shortcut = {};  ///< Listed by Help ▸ Keyboard shortcuts.
  QString tip = {};            ///< The tooltip.
  QIcon icon = {};
  bool checkable = false;   ///< Also when `toggled` is set.
  bool checked = false;     ///< The first state of a checkable; the default if remembered.
  QString remembered = {};  ///< QSettings key that keeps a checkable's state between runs.
  QVariant data = {};       ///< What a choice stands for (QAction::data).
  QString status_tip = {};  ///< What the status bar says while the pointer is on it.
  std::function<void()> triggered = {};    ///< When chosen: a click, its shortcut, trigger().
  std::function<void(bool)> toggled = {};  ///< When its check changes, by a click or by code.
  /// An action made elsewhere (the toolbar's, the undo stack's), shown here too; this row's
  /// shortcut and tip, when given, are set on it.
  QAction* shared = nullptr;
  QAction** keep = nullptr;          ///< Where to keep the action made, for the window's use.
  std::vector<MenuItem> items = {};  ///< A submenu's entries.
  bool tips_shown = false;           ///< A submenu shows its entries' tips.
  /// A submenu of exclusive choices (its checkable entries): where to keep their group.
  QActionGroup** choice = nullptr;
  QMenu** keep_menu = nullptr;  ///< Where to keep the submenu made (one that code fills).
};

/// The action of an action row, a child of `parent`, with its handlers connected. A
/// remembered one starts in its saved state, and its `toggled` runs once with that state.
QAction* make_action(QObject* parent, const MenuItem& row);
/// Adds the entries of `items` to `menu` (the actions made are its children).
void add_items(QMenu* menu, const std::vector<MenuItem>& items);
/// Adds the menus of `menus` (submenu rows) to the menu bar.
void add_menus(QMenuBar* bar, const std::vector<MenuItem>& menus);

}  // namespace smarm::ui
