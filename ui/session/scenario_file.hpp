// The scenario document of the window: the file its settings came from or went to, whether
// they changed since (the title's `*`), and the recent files (kept in QSettings).
#pragma once

#include <QObject>
#include <QString>
#include <QStringList>
#include <string>
#include <vector>

#include "core/scenario/scenario.hpp"

namespace smarm::ui {

class ScenarioFile : public QObject {
  Q_OBJECT

 public:
  explicit ScenarioFile(const Scenario& opened, QObject* parent = nullptr);

  /// Reads a scenario file; throws ScenarioError (naming the file) and changes nothing.
  Scenario open(const QString& path);
  /// Writes `s` whole or not at all (its name from the file when it has none); throws
  /// FileError. Returns what was written.
  Scenario save(const QString& path, const Scenario& s);
  /// A preset (not a file) replaced the settings: Save will ask where.
  void opened_preset(const Scenario& s);
  /// A lesson's step loaded `s`: as a preset does, it is what counts as unchanged.
  void opened_lesson(const Scenario& s) { opened_preset(s); }
  /// A lesson's step set these "KEY=VALUE" assignments live: they are not the user's edits,
  /// so they apply to what counts as unchanged too (the user's own edits still show).
  void lesson_applied(const std::vector<std::string>& set);
  /// A session's: its settings came from (or went to) `path` ("" for none), where `saved`
  /// was saved.
  void restore(const QString& path, const Scenario& saved);

  const QString& path() const { return path_; }
  const Scenario& saved() const { return saved_; }
  bool modified(const Scenario& current) const { return !(current == saved_); }

  QStringList recent() const;

 signals:
  void recent_changed();

 private:
  void add_recent(const QString& path);

  QString path_;
  Scenario saved_;
};

}  // namespace smarm::ui
