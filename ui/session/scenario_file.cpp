#include "ui/session/scenario_file.hpp"

#include <QFileInfo>
#include <QSettings>
#include <nlohmann/json.hpp>

#include "core/base/file_io.hpp"
#include "core/lesson/lesson.hpp"

namespace smarm::ui {

ScenarioFile::ScenarioFile(const Scenario& opened, QObject* parent)
    : QObject(parent), saved_(opened) {}

Scenario ScenarioFile::open(const QString& path) {
  Scenario s = load_scenario_file(path.toStdString());
  saved_ = s;
  path_ = path;
  add_recent(path);
  return s;
}

Scenario ScenarioFile::save(const QString& path, const Scenario& current) {
  Scenario s = current;
  if (s.name.empty() || s.name == "untitled")
    s.name = QFileInfo(path).completeBaseName().toStdString();
  AtomicFile out(path.toStdString());
  out.stream() << scenario_to_json(s).dump(2) << '\n';
  out.commit();
  saved_ = s;
  path_ = path;
  add_recent(path);
  return s;
}

void ScenarioFile::opened_preset(const Scenario& s) {
  saved_ = s;
  path_.clear();
}

void ScenarioFile::lesson_applied(const std::vector<std::string>& set) {
  try {
    saved_ = apply_assignments(saved_, set, "lesson");
  } catch (const std::exception&) {
    // The saved settings are of another kind than the lesson's (the user switched the
    // controller): they stay, and the difference shows as the user's.
  }
}

void ScenarioFile::restore(const QString& path, const Scenario& saved) {
  saved_ = saved;
  path_ = path;
}

QStringList ScenarioFile::recent() const { return QSettings().value("recentFiles").toStringList(); }

void ScenarioFile::add_recent(const QString& path) {
  QSettings settings;
  QStringList recent = settings.value("recentFiles").toStringList();
  recent.removeAll(path);
  recent.prepend(path);
  while (recent.size() > 8) recent.removeLast();
  settings.setValue("recentFiles", recent);
  emit recent_changed();
}

}  // namespace smarm::ui
