#include "ui/window/file_commands.hpp"

#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QStatusBar>
#include <memory>

#include "core/lesson/lesson.hpp"
#include "ui/panels/export_dialog.hpp"
#include "ui/panels/fit_dialog.hpp"
#include "ui/session/last_folders.hpp"
#include "ui/widgets/parameter_editor.hpp"
#include "ui/window/error_box.hpp"
#include "ui/window/main_window.hpp"

namespace smarm::ui {

FileCommands::FileCommands(MainWindow& window) : window_(window) {}

bool FileCommands::settle_unsaved(const QString& what) {
  if (!window_.modified() || window_.replaying()) return true;
  const QString name = QString::fromStdString(window_.scenario().name);
  QMessageBox box(QMessageBox::Question, "Unsaved changes",
                  QString("The scenario “%1” has changes that are not saved. Save them before %2?")
                      .arg(name, what),
                  QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, &window_);
  box.setObjectName("unsaved_changes");
  box.setDefaultButton(QMessageBox::Save);
  const int answer = box.exec();
  if (answer == QMessageBox::Cancel) return false;
  if (answer == QMessageBox::Save) {
    QString path = window_.current_file();
    if (path.isEmpty()) {
      path = QFileDialog::getSaveFileName(&window_, "Save scenario",
                                          in_last_folder(FileKind::scenario, name + ".json"),
                                          "Scenarios (*.json)");
      remember_folder(FileKind::scenario, path);
    }
    QString error;
    if (path.isEmpty() || !window_.save_scenario(path, &error)) {
      if (!error.isEmpty()) show_error(&window_, "Cannot save the scenario", error);
      return false;
    }
  }
  return true;
}

void FileCommands::open() {
  if (!settle_unsaved("opening another")) return;
  const QString path =
      QFileDialog::getOpenFileName(&window_, "Open scenario", last_folder(FileKind::scenario),
                                   "Scenarios (*.json);;All files (*)");
  if (path.isEmpty()) return;
  remember_folder(FileKind::scenario, path);
  QString error;
  if (!window_.open_scenario(path, &error)) show_error(&window_, "Cannot open the scenario", error);
}

void FileCommands::open_recent(const QString& path) {
  if (!settle_unsaved("opening another")) return;
  QString error;
  if (!window_.open_scenario(path, &error)) show_error(&window_, "Cannot open the scenario", error);
}

void FileCommands::save(bool ask_where) {
  QString path = window_.current_file();
  if (ask_where || path.isEmpty()) {
    const QString suggestion =
        path.isEmpty() ? in_last_folder(FileKind::scenario,
                                        QString::fromStdString(window_.scenario().name) + ".json")
                       : path;
    path =
        QFileDialog::getSaveFileName(&window_, "Save scenario", suggestion, "Scenarios (*.json)");
    if (path.isEmpty()) return;
    remember_folder(FileKind::scenario, path);
    if (QFileInfo(path).suffix().isEmpty()) path += ".json";
  }
  QString error;
  if (!window_.save_scenario(path, &error)) show_error(&window_, "Cannot save the scenario", error);
}

void FileCommands::export_csv(bool visible_only) {
  QString path = QFileDialog::getSaveFileName(
      &window_, "Export CSV",
      in_last_folder(FileKind::csv_export,
                     QString::fromStdString(window_.scenario().name) + ".csv"),
      "CSV (*.csv)");
  if (path.isEmpty()) return;
  remember_folder(FileKind::csv_export, path);
  if (QFileInfo(path).suffix().isEmpty()) path += ".csv";
  QString error;
  if (!window_.export_csv(path, visible_only, &error)) {
    show_error(&window_, "Cannot export the CSV log", error);
  }
}

void FileCommands::export_figure() {
  const auto e = ask_figure_export(
      &window_, in_last_folder(FileKind::figure_export,
                               QString::fromStdString(window_.scenario().name) + ".png"));
  if (!e) return;
  remember_folder(FileKind::figure_export, e->path);
  QString error;
  const bool ok = e->whole_run ? window_.export_run_figure(e->path, e->options, &error)
                               : window_.export_figure(e->path, e->options, &error);
  if (!ok) show_error(&window_, "Cannot export the figure", error);
}

void FileCommands::replay() {
  const QString path =
      QFileDialog::getOpenFileName(&window_, "Replay a CSV log", last_folder(FileKind::replay),
                                   "CSV logs (*.csv);;All files (*)");
  if (path.isEmpty()) return;
  remember_folder(FileKind::replay, path);
  QString error;
  if (!window_.open_replay(path, &error)) show_error(&window_, "Cannot replay the log", error);
}

void FileCommands::open_lesson_file() {
  const QString path =
      QFileDialog::getOpenFileName(&window_, "Open a lesson", last_folder(FileKind::lesson),
                                   "Lessons (*.json *.md);;All files (*)");
  if (path.isEmpty()) return;
  remember_folder(FileKind::lesson, path);
  try {
    const Lesson l = load_lesson_file(path.toStdString());
    if (settle_unsaved("starting the lesson")) window_.open_lesson(l);
  } catch (const std::exception& e) {
    show_error(&window_, "Cannot open the lesson", QString::fromUtf8(e.what()));
  }
}

void FileCommands::open_session() {
  if (!settle_unsaved("opening a session")) return;
  const QString path =
      QFileDialog::getOpenFileName(&window_, "Open session", last_folder(FileKind::session),
                                   "Sessions (*.smarm-session);;All files (*)");
  if (path.isEmpty()) return;
  remember_folder(FileKind::session, path);
  QString error;
  if (!window_.open_session(path, &error)) show_error(&window_, "Cannot open the session", error);
}

void FileCommands::save_session() {
  const QString base = QFileInfo(window_.current_file()).completeBaseName();
  const QString name =
      (base.isEmpty() ? QString::fromStdString(window_.scenario().name) : base) + ".smarm-session";
  QString path = QFileDialog::getSaveFileName(&window_, "Save session",
                                              in_last_folder(FileKind::session, name),
                                              "Sessions (*.smarm-session)");
  if (path.isEmpty()) return;
  if (QFileInfo(path).suffix().isEmpty()) path += ".smarm-session";
  remember_folder(FileKind::session, path);
  QString error;
  if (!window_.save_session(path, &error)) show_error(&window_, "Cannot save the session", error);
}

void FileCommands::fit_to_log() {
  auto* dialog = new FitDialog(window_.scenario(), &window_);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  // The fitted plant goes the way an edit of the Plant parameters tab goes.
  QObject::connect(dialog, &FitDialog::apply_requested, window_.parameter_editor(),
                   &ParameterEditor::parameters_changed);
  // The log replayed with the fitted model over it, on the plots: Run goes back to the
  // simulation.
  QObject::connect(dialog, &FitDialog::fitted_run_ready, &window_, [this](const FittedRun& run) {
    const QString name = QFileInfo(run.log_path).fileName();
    ReplayLog log;
    log.path = run.log_path;
    log.title = "fit to " + name;
    log.samples = run.measured;
    log.scenario = run.scenario;
    auto fitted = std::make_shared<RunHistory>();
    fitted->append(run.model);
    log.fitted = std::move(fitted);
    window_.show_replay(std::move(log));
    window_.statusBar()->showMessage(
        QString("%1 (black) and the fitted model (blue): Apply keeps its values; Run returns to "
                "the simulation")
            .arg(name));
  });
  dialog->show();
}

}  // namespace smarm::ui
