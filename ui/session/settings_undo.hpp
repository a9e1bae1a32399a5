// Undo and redo of the simulation's settings as a QUndoStack of scenario snapshots. Each
// change the simulation *applied* is one command (a refused change never reaches it); an
// undo or redo sends a snapshot back, and the simulation's echo of it is recognised by its
// content, not counted.
#pragma once

#include <QObject>
#include <QUndoStack>
#include <functional>
#include <optional>

#include "core/scenario/scenario.hpp"

namespace smarm::ui {

/// What a change did, for the Edit menu and markers: "K 10 → 5", "reference", "preset step".
QString describe_change(const Scenario& before, const Scenario& after);
/// Whether a live change could tell the two apart (controller, actuator, plant, reference,
/// compare list).
bool same_settings(const Scenario& a, const Scenario& b);
/// What a change touched, by name without values ("controller.K", "reference sine>constant"):
/// consecutive changes of the same fields (a slider's drag, typing into one box) are one
/// undo step and one marker.
QStringList changed_fields(const Scenario& before, const Scenario& after);

class SettingsUndo : public QObject {
  Q_OBJECT

 public:
  /// `send(s, restart)` puts the settings of s into the simulation: live from the current
  /// time, or (restart) by reloading s as a new run.
  explicit SettingsUndo(std::function<void(const Scenario&, bool restart)> send,
                        QObject* parent = nullptr);

  QUndoStack* stack() { return &stack_; }
  bool can_undo() const { return stack_.canUndo(); }
  bool can_redo() const { return stack_.canRedo(); }
  void undo() { stack_.undo(); }
  void redo() { stack_.redo(); }

  /// The simulation applied a live change from `before` to `after`.
  void applied(const Scenario& before, const Scenario& after);
  /// The simulation restarted on `after` (a preset or a file opened; a reset changes nothing).
  void restarted(const Scenario& before, const Scenario& after);

 private:
  class Change;
  void send(const Scenario& s, bool restart);
  bool is_echo(const Scenario& s);

  std::function<void(const Scenario&, bool)> send_;
  QUndoStack stack_;
  std::optional<Scenario> expected_;  ///< What the simulation reports after our own send.
};

}  // namespace smarm::ui
