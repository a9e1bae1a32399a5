// The Help menu's texts, and the box that shows them.
#pragma once

#include <QString>

class QMenuBar;
class QWidget;

namespace smarm::ui {

/// Help ▸ About: the version and git revision (as `smarm --version`), the paper, and the
/// libraries with their licences.
QString about_text();
/// Help ▸ Quick start: what each area shows and four demos (bundled, offline).
QString quick_start_text();
/// Help ▸ Keyboard shortcuts: every action of `menus` with a shortcut, read from the menus
/// themselves (so the list cannot go stale), and the keys that are no menu's.
QString keyboard_shortcuts_text(const QMenuBar& menus);
/// Shows `html` in a box of its own (not modal; it deletes itself when closed).
void show_help(QWidget* parent, const QString& title, const QString& html);

}  // namespace smarm::ui
