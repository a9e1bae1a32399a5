// The folder each file dialog was last in, remembered between launches (QSettings
// "folders/KIND"): the next dialog of the same kind opens there. (The recording dialog keeps
// its own, "record/folder", in ui/media.)
#pragma once

#include <QString>

namespace smarm::ui {

/// The window's file dialogs, each with a folder of its own.
enum class FileKind { scenario, csv_export, figure_export, lesson, session, replay };

/// The folder the dialog of `kind` last chose a file in ("" before the first time).
QString last_folder(FileKind kind);
/// Remembers the folder of the file `path` for the dialog of `kind`.
void remember_folder(FileKind kind, const QString& path);
/// Where a dialog of `kind` starts: `name` in its last folder (just `name` before the first
/// time).
QString in_last_folder(FileKind kind, const QString& name);

}  // namespace smarm::ui
