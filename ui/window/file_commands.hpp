// The commands that ask first: which file to open, save, export to or replay (the window's
// own function then does it, and a failure is shown with its reason), and whether to save
// the changes that are not saved before they are replaced. Each dialog opens in the folder
// its kind last chose a file in (ui/session/last_folders.hpp).
#pragma once

#include <QString>

namespace smarm::ui {

class MainWindow;

class FileCommands {
 public:
  /// Commands of `window` (which must outlive them).
  explicit FileCommands(MainWindow& window);

  /// Unsaved changes (the title's `*`) ask first: Save (true once saved), Discard (true) or
  /// Cancel (false). `what` ends the question: "Save them before closing?".
  bool settle_unsaved(const QString& what);

  /// File ▸ Open scenario… (after settling unsaved changes).
  void open();
  /// File ▸ Open recent: the file at `path` (after settling unsaved changes).
  void open_recent(const QString& path);
  /// File ▸ Save scenario (asking where when it has no file yet) or Save scenario as….
  void save(bool ask_where);
  /// File ▸ Export CSV: the whole run, or the visible range.
  void export_csv(bool visible_only);
  /// File ▸ Export figure: the plots as they are, or the whole run in a layout.
  void export_figure();
  /// File ▸ Replay a CSV log….
  void replay();
  /// File ▸ Fit to a log…: the fit dialog (ui/panels/fit_dialog.hpp) on the scenario now; its
  /// Apply sends the fitted plant as the Plant parameters tab does, one undoable change.
  void fit_to_log();
  /// Help ▸ Lessons ▸ Open a lesson file… (after settling unsaved changes).
  void open_lesson_file();
  /// File ▸ Open session… (after settling unsaved changes) and File ▸ Save session….
  void open_session();
  void save_session();

 private:
  MainWindow& window_;
};

}  // namespace smarm::ui
