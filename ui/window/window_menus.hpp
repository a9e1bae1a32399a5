// The window's menu bar as a table (ui/window/menu_table.hpp): File, Edit, Simulation,
// Presets, Compare, Rig, View and Help, each entry a row that calls the window's own functions
// (PlotJuggler keeps its menu bar apart from its window the same way).
#pragma once

#include <QObject>
#include <vector>

#include "ui/window/menu_table.hpp"

class QUndoStack;

namespace smarm::ui {

class FileCommands;
class MainWindow;
class RunToolbar;
class ScenarioFile;
class SimulationThread;

class WindowMenus : public QObject {
  Q_OBJECT

 public:
  /// What the menus share with the rest of the window.
  struct Parts {
    FileCommands* files;      ///< The commands that ask for a file first.
    RunToolbar* toolbar;      ///< Run, Step, Reset, Follow live and Reset view, in menus too.
    QAction* record;          ///< File ▸ Record video (the recording's own action).
    QUndoStack* undo;         ///< Edit ▸ Undo and Redo.
    ScenarioFile* file;       ///< File ▸ Open recent.
    SimulationThread* sim;    ///< Simulation ▸ Run past the end.
    QAction* rig_connect;     ///< Rig ▸ Connect… (RigControl's).
    QAction* rig_disconnect;  ///< Rig ▸ Disconnect.
  };
  /// Fills the menu bar of `window`.
  WindowMenus(MainWindow& window, const Parts& parts);

  /// Compare ▸ Compare controllers; its check mark follows what runs, not the click.
  QAction* compare() const { return compare_; }
  /// Help ▸ Model.
  QAction* model() const { return model_; }
  /// Simulation ▸ Run past the end (remembered).
  QAction* run_past_end() const { return run_past_end_; }
  /// Checks the entries of View ▸ Show and View ▸ Text and line size that these are.
  void show_presentation(const QString& parts, double text_scale);

 private:
  std::vector<MenuItem> table();
  std::vector<MenuItem> preset_items();
  std::vector<MenuItem> view_items();
  std::vector<MenuItem> lesson_items();
  void rebuild_recent();
  void copy_plots();
  /// Simulation ▸ Pause at…: asks the time, and the window pauses there.
  void pause_at();

  MainWindow& window_;
  Parts parts_;
  QAction* compare_ = nullptr;
  QAction* run_past_end_ = nullptr;
  QAction* model_ = nullptr;
  QMenu* recent_ = nullptr;
  QActionGroup* shown_ = nullptr;
  QActionGroup* sized_ = nullptr;
  QActionGroup* enlarged_ = nullptr;
};

}  // namespace smarm::ui
