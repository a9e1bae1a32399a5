#include "ui/session/last_folders.hpp"

#include <QDir>
#include <QFileInfo>
#include <QSettings>

namespace smarm::ui {
namespace {

QString key_of(FileKind kind) {
  switch (kind) {
    case FileKind::scenario:
      return "folders/scenario";
    case FileKind::csv_export:
      return "folders/csv_export";
    case FileKind::figure_export:
      return "folders/figure_export";
    case FileKind::lesson:
      return "folders/lesson";
    case FileKind::session:
      return "folders/session";
    case FileKind::replay:
      break;
  }
  return "folders/replay";
}

}  // namespace

QString last_folder(FileKind kind) { return QSettings().value(key_of(kind)).toString(); }

void remember_folder(FileKind kind, const QString& path) {
  if (path.isEmpty()) return;
  QSettings().setValue(key_of(kind), QFileInfo(path).absolutePath());
}

QString in_last_folder(FileKind kind, const QString& name) {
  const QString folder = last_folder(kind);
  return folder.isEmpty() ? name : QDir(folder).filePath(name);
}

}  // namespace smarm::ui
